grasp_add_plugin(grasp_localisation_stereo_tracker_tcp SOURCES stereo_tracker_tcp.cpp tracker_client.cpp
                 LINK grasp_tracker Threads::Threads)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_localisation_stereo_tracker_tcp tests/stereo_tracker_tcp_test.cpp)
  target_compile_definitions(grasp_localisation_stereo_tracker_tcp_test PRIVATE
                             GRASP_TRACKER_SIM="$<TARGET_FILE:tracker-sim>")
  target_link_libraries(grasp_localisation_stereo_tracker_tcp_test PRIVATE grasp_tracker_sim_control grasp_config)
  add_dependencies(grasp_localisation_stereo_tracker_tcp_test tracker-sim)
endif()
