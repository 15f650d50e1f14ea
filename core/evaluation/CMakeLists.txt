# The evaluation standard (docs/evaluation.md): trial phases and outcome codes, randomised conditions, rates with
# Wilson intervals.
grasp_add_component(evaluation
  SOURCES src/trial.cpp src/statistics.cpp
  PUBLIC grasp_physics grasp_geometry)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(evaluation SOURCES tests/trial_test.cpp tests/statistics_test.cpp)
endif()
