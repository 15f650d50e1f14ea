add_executable(core_tests
  atomic_file_test.cpp
  candidate_views_test.cpp
  dataset_io_test.cpp
  frame_tree_test.cpp
  journal_test.cpp
  mesh_bvh_test.cpp
  json_schema_test.cpp
  pipeline_test.cpp
  plugin_config_test.cpp
  plugin_loading_test.cpp
  pose_test.cpp
  process_test.cpp
  registry_test.cpp
  selector_test.cpp)
target_link_libraries(core_tests PRIVATE grasp_test_support grasp_scene GTest::gtest_main)
# The loading tests open the built plugins and the broken fixtures.
add_dependencies(core_tests grasp-plugin-probe grasp_scoring_euclidean grasp_postprocessing_load_candidates
                 grasp_postprocessing_distance_filter grasp_postprocessing_obj_angle_twin grasp_postprocessing_tcp_angle_twin broken_future_abi broken_missing_symbol
                 broken_null_entry broken_crash_in_entry broken_hang_in_create fixture_expensive_hash grasp_scoring_depth
                 grasp_scoring_object_distance grasp_scoring_tcp_angles grasp_scoring_workspace)
gtest_discover_tests(core_tests DISCOVERY_MODE PRE_TEST)

add_executable(quality_tests grasp_quality_test.cpp)
target_link_libraries(quality_tests PRIVATE grasp_quality GTest::gtest_main)
gtest_discover_tests(quality_tests DISCOVERY_MODE PRE_TEST)

add_executable(tool_link_tests host_link_test.cpp)
target_link_libraries(tool_link_tests PRIVATE grasp_tool_link grasp_handler_tool_logic GTest::gtest_main)
gtest_discover_tests(tool_link_tests DISCOVERY_MODE PRE_TEST)
