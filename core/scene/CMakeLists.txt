# Scene files for selection requests and synthesis jobs: point clouds through PCL, models through assimp. PCL stays
# inside this component's sources, so only what reads scenes pays for it.
grasp_add_component(scene
  SOURCES src/scene_files.cpp
  PUBLIC GraspPlanner::sdk
  PRIVATE grasp_util pcl_common pcl_io assimp::assimp)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(scene SOURCES tests/scene_files_test.cpp LINK grasp_test_support grasp_util)
endif()
