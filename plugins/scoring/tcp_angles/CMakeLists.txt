grasp_add_plugin(grasp_scoring_tcp_angles SOURCES tcp_angles.cpp LINK grasp_geometry)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_scoring_tcp_angles tests/tcp_angles_test.cpp)
endif()
