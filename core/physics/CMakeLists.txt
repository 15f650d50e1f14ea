# Physics for grasp trials (docs/evaluation.md): an engine-independent scene and simulation, and the MuJoCo engine.
grasp_add_component(physics
  SOURCES src/mujoco_engine.cpp src/mjcf.cpp
  PUBLIC grasp_geometry Eigen3::Eigen
  PRIVATE mujoco::mujoco)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(physics SOURCES tests/physics_test.cpp)
endif()
