# The handler tool. The protocol codec is portable C++14 compiled into the firmware (avr-g++) and, here, into the
# host library the daemon and the tests use.
add_library(grasp_handler_protocol STATIC protocol/handler_protocol.cpp)
target_include_directories(grasp_handler_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/protocol)
set_target_properties(grasp_handler_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The tool's logic (state machine, buttons, link layer): the same sources as the firmware, built for the host.
add_library(grasp_handler_tool_logic STATIC handler_tool/tool.cpp)
target_include_directories(grasp_handler_tool_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool)
target_link_libraries(grasp_handler_tool_logic PUBLIC grasp_handler_protocol)

if(GRASP_BUILD_TESTS)
  add_executable(handler_tool_tests handler_tool/tests/tool_test.cpp)
  target_link_libraries(handler_tool_tests PRIVATE grasp_handler_tool_logic GTest::gtest_main)
  gtest_discover_tests(handler_tool_tests DISCOVERY_MODE PRE_TEST)
  add_executable(handler_protocol_tests protocol/tests/protocol_test.cpp)
  target_link_libraries(handler_protocol_tests PRIVATE grasp_handler_protocol GTest::gtest_main)
  target_compile_definitions(handler_protocol_tests PRIVATE GRASP_PROTOCOL_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/protocol/corpus")
  gtest_discover_tests(handler_protocol_tests DISCOVERY_MODE PRE_TEST)
endif()
