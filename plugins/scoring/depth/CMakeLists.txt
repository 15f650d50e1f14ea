grasp_add_plugin(grasp_scoring_depth SOURCES depth.cpp )
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_scoring_depth tests/depth_test.cpp)
endif()
