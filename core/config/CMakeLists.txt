# Configuration files: YAML read with the location of every node, turned into JSON for plugins, and checked against
# a JSON Schema subset (docs/decisions/0003).
grasp_add_component(config
  SOURCES src/gripper_description.cpp src/json_schema.cpp src/plugin_config.cpp src/section.cpp src/yaml_file.cpp
  PUBLIC grasp_sdk grasp_util yaml-cpp nlohmann_json::nlohmann_json)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(config SOURCES tests/json_schema_test.cpp tests/plugin_config_test.cpp tests/section_test.cpp)
endif()
