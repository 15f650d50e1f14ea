grasp_add_plugin(grasp_localisation_static_pose SOURCES static_pose.cpp LINK Eigen3::Eigen)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_localisation_static_pose tests/static_pose_test.cpp)
endif()
