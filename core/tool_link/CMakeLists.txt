# The host's end of the handler tool's link (acks, retries, heartbeat, handshake; the codec is shared with the
# firmware) and LibSerial for the port, so that only the daemon and the tool's tests pay for them.
grasp_add_component(tool_link
  SOURCES src/host_link.cpp src/serial_tool.cpp
  PUBLIC grasp_handler_protocol
  PRIVATE PkgConfig::libserial)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(tool_link SOURCES tests/host_link_test.cpp LINK grasp_handler_tool_logic)
endif()
