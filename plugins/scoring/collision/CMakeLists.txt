add_library(grasp_collision_index STATIC scene_index.cpp)
set_target_properties(grasp_collision_index PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(grasp_collision_index PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_collision_index PUBLIC Eigen3::Eigen)

grasp_add_plugin(grasp_scoring_collision SOURCES collision.cpp LINK grasp_collision_index grasp_scene grasp_util)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_scoring_collision tests/collision_test.cpp)
  target_link_libraries(grasp_scoring_collision_test PRIVATE grasp_collision_index pcl_common pcl_filters)  # VoxelGrid: the reference
endif()
