# Poses, ZYX angles, pose averaging, the frame tree and mesh ray casting: Eigen (and header-only nlohmann-json), so
# built-in plugins may link it too.
grasp_add_component(geometry
  SOURCES src/frame_tree.cpp src/pose.cpp src/pose_average.cpp src/pose_json.cpp src/mesh_bvh.cpp
          src/mesh_surface.cpp
  PUBLIC GraspPlanner::sdk Eigen3::Eigen nlohmann_json::nlohmann_json)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(geometry SOURCES tests/frame_tree_test.cpp tests/mesh_bvh_test.cpp tests/mesh_surface_test.cpp
                           tests/pose_test.cpp
                           LINK grasp_scene grasp_test_support)
endif()
