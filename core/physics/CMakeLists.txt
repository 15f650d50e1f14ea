# Physics for grasp trials (docs/evaluation.md): an engine-independent scene and simulation, the MuJoCo engine, and
# convex parts for meshes that are not convex.
grasp_add_component(physics
  SOURCES src/mujoco_engine.cpp src/mjcf.cpp src/convex_parts.cpp
  PUBLIC grasp_geometry grasp_sdk Eigen3::Eigen
  PRIVATE mujoco::mujoco)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(physics SOURCES tests/physics_test.cpp tests/convex_parts_test.cpp tests/jaw_model_test.cpp
                           LINK grasp_scene grasp_test_support mujoco::mujoco)
endif()
