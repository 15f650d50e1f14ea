grasp_add_plugin(grasp_postprocessing_tcp_angle_twin SOURCES tcp_angle_twin.cpp LINK Eigen3::Eigen)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_postprocessing_tcp_angle_twin tests/tcp_angle_twin_test.cpp)
endif()
