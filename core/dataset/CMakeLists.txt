# The candidate dataset standard: the model, the fast reader and the canonical writer, and the registry of method
# and gripper types.
grasp_add_component(dataset
  SOURCES src/candidate.cpp src/candidate_json.cpp src/extra_writer.cpp src/fast_yaml.cpp src/io.cpp src/registry.cpp src/sample_candidates.cpp
  PUBLIC grasp_geometry grasp_util yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE grasp_config)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(dataset SOURCES tests/dataset_io_test.cpp tests/registry_test.cpp tests/sample_candidates_test.cpp tests/yaml_readers_test.cpp LINK grasp_test_support grasp_sdk grasp_config)
endif()
