# Tests that run the real binaries (grasp, the probe helper) on real plugin libraries and files.
add_executable(integration_tests cli_test.cpp conformance_test.cpp convert_test.cpp install_test.cpp postprocess_test.cpp select_test.cpp
               synth_test.cpp evaluate_test.cpp)
target_link_libraries(integration_tests PRIVATE grasp_test_support grasp_web GTest::gtest_main)
target_compile_definitions(integration_tests PRIVATE GRASP_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(integration_tests grasp grasp-plugin-probe broken_plugins grasp_scoring_euclidean grasp_postprocessing_tcp_angle_twin grasp_localisation_static_pose
  grasp_synthesis_surface_sampler grasp_postprocessing_load_candidates
  grasp_postprocessing_distance_filter grasp_postprocessing_obj_angle_twin)
gtest_discover_tests(integration_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 600)

# graspd end to end, with the tool's twin, tracker-sim and real sockets.
add_executable(graspd_tests graspd_test.cpp)
target_link_libraries(graspd_tests PRIVATE grasp_test_support grasp_teaching_cell GTest::gtest_main)
add_dependencies(graspd_tests graspd grasp-demo handler-tool-twin tracker-sim grasp_localisation_stereo_tracker_tcp
                 grasp_localisation_static_pose grasp_scoring_euclidean grasp-plugin-probe)
gtest_discover_tests(graspd_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# The handler tool end to end: the firmware ELF in simavr and the software twin, each driven by the host's serial
# code while the buttons are pressed through the stand-in's console. The programs' and the ELF's paths come from the
# test harness, so the test compiles the same in every clone.
add_executable(handler_tool_scenario_tests tool_scenarios_test.cpp)
target_link_libraries(handler_tool_scenario_tests PRIVATE grasp_tool_link grasp_teaching_cell grasp_handler_tool_logic
                      grasp_test_support GTest::gtest_main)
add_dependencies(handler_tool_scenario_tests handler-tool-sim handler-tool-twin)
if(GRASP_BUILD_FIRMWARE)
  add_dependencies(handler_tool_scenario_tests handler_tool_firmware)
endif()
gtest_discover_tests(handler_tool_scenario_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 60)
