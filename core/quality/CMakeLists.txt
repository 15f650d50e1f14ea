# Grasp quality for synthesis: friction cones, contact wrenches, force closure, Ferrari–Canny ε and hull volume
# through qhull, the exact two-contact ε, robust quality.
grasp_add_component(quality
  SOURCES src/grasp_quality.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE Qhull::qhull_r)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(quality SOURCES tests/grasp_quality_test.cpp)
endif()
