# The plugin conformance suite (docs/conformance.md): its checks and the runner that isolates each in a child.
grasp_add_component(conformance
  SOURCES src/checks.cpp src/check_support.cpp src/library_checks.cpp src/descriptor_checks.cpp
          src/lifecycle_checks.cpp src/config_checks.cpp src/kind_checks.cpp src/runner.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE grasp_config grasp_dataset grasp_plugins grasp_util)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(conformance SOURCES tests/check_table_test.cpp tests/runner_test.cpp LINK grasp_test_support)
endif()
