grasp_add_plugin(grasp_scoring_object_distance SOURCES object_distance.cpp )
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_scoring_object_distance tests/object_distance_test.cpp)
endif()
