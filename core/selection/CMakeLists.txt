# The run-time selection cascade: scoring plugins as stages, eager and lazy ranking (docs/decisions/0008).
grasp_add_component(selection
  SOURCES src/selector.cpp src/chunk_workers.cpp
  PUBLIC grasp_dataset grasp_geometry grasp_plugins GraspPlanner::sdk
  PRIVATE grasp_config Threads::Threads)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(selection SOURCES tests/chunk_workers_test.cpp tests/selector_test.cpp
    LINK grasp_test_support
    DEPENDS grasp-plugin-probe grasp_scoring_euclidean grasp_scoring_depth grasp_scoring_object_distance
            grasp_scoring_tcp_angles grasp_scoring_workspace fixture_expensive_hash)
endif()
