# The evaluation standard (docs/evaluation.md): trial phases and outcome codes, randomised conditions, rates with
# Wilson intervals, evaluation files and their runs over datasets.
grasp_add_component(evaluation
  SOURCES src/trial.cpp src/statistics.cpp src/evaluation_file.cpp src/evaluation.cpp src/html_report.cpp
          src/trial_log.cpp
  PUBLIC grasp_dataset grasp_physics grasp_geometry nlohmann_json::nlohmann_json
  PRIVATE grasp_config grasp_scene grasp_util grasp_sdk)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(evaluation SOURCES tests/trial_test.cpp tests/statistics_test.cpp
                                               tests/evaluation_file_test.cpp tests/trial_log_test.cpp
                                               tests/evaluation_test.cpp tests/evaluation_steps_test.cpp
                           LINK grasp_test_support)
endif()
