# The plugin conformance suite (docs/conformance.md): its checks and the runner that isolates each in a child.
grasp_add_component(conformance
  SOURCES src/checks.cpp src/runner.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE grasp_config grasp_dataset grasp_plugins grasp_util)
