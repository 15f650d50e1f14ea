grasp_add_plugin(grasp_scoring_euclidean SOURCES euclidean.cpp)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_scoring_euclidean tests/euclidean_test.cpp)
endif()
