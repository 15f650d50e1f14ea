# Other tools' grasp files to and from the dataset standard (docs/formats.md): moveit_msgs, GraspIt! worlds, ACRONYM
# HDF5, graspnetAPI arrays and Isaac grasp YAML, through the registry's conventions.
grasp_add_component(interop
  SOURCES src/formats.cpp src/frames.cpp src/npy.cpp src/graspnet.cpp src/isaac_grasp.cpp src/moveit_msgs.cpp src/postures.cpp
          src/graspit.cpp src/acronym.cpp src/convert.cpp
  PUBLIC grasp_dataset grasp_geometry grasp_util grasp_sdk
  PRIVATE grasp_config PkgConfig::TINYXML2 HDF5::HDF5)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(interop SOURCES tests/hand_checked_test.cpp tests/hostile_files_test.cpp
                                           tests/round_trip_test.cpp tests/samples_test.cpp
                           LINK grasp_test_support grasp_config HDF5::HDF5)
endif()
