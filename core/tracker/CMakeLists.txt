# The stereo tracker's wire protocol (docs/protocol/stereo-tracker.md), shared by stereo_tracker_tcp and
# tracker-sim.
grasp_add_component(tracker
  SOURCES src/tracker_protocol.cpp
  PUBLIC grasp_geometry nlohmann_json::nlohmann_json
  PRIVATE grasp_util)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(tracker SOURCES tests/tracker_protocol_test.cpp LINK grasp_test_support)
endif()
