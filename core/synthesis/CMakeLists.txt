# Synthesis jobs (`grasp synth`): the job file, the mesh, the plugin run.
grasp_add_component(synthesis
  SOURCES src/synthesis_job.cpp
  PUBLIC grasp_dataset grasp_plugins nlohmann_json::nlohmann_json
  PRIVATE grasp_config grasp_scene grasp_util)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(synthesis SOURCES tests/synthesis_job_test.cpp LINK grasp_test_support)
endif()
