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

# The firmware itself, cross-compiled with avr-g++ (gcc-avr, avr-libc) into .elf and .hex, checked against its flash
# and RAM budgets on every build.
option(GRASP_BUILD_FIRMWARE "build the handler tool's firmware with avr-g++" ON)
if(GRASP_BUILD_FIRMWARE)
  find_program(AVR_GXX avr-g++ REQUIRED)
  find_program(AVR_OBJCOPY avr-objcopy REQUIRED)
  find_program(AVR_SIZE avr-size REQUIRED)
  set(firmware_sources ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/avr/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/tool.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/protocol/handler_protocol.cpp)
  set(firmware_elf ${PROJECT_BINARY_DIR}/firmware/handler_tool.elf)
  set(firmware_hex ${PROJECT_BINARY_DIR}/firmware/handler_tool.hex)
  add_custom_command(
    OUTPUT ${firmware_elf} ${firmware_hex}
    COMMAND ${AVR_GXX} -mmcu=atmega328p -DF_CPU=16000000UL -Os -g -std=gnu++14 -Wall -Wextra -Werror
            -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections
            -I${CMAKE_CURRENT_SOURCE_DIR}/protocol -Wl,--gc-sections ${firmware_sources} -o ${firmware_elf}
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom ${firmware_elf} ${firmware_hex}
    COMMAND ${CMAKE_COMMAND} -DSIZE_TOOL=${AVR_SIZE} -DELF=${firmware_elf} -DFLASH_BUDGET=30720 -DRAM_BUDGET=1536
            -P ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/avr/check_size.cmake
    DEPENDS ${firmware_sources} ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/tool.hpp ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/main_loop.hpp ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/pins.hpp
            ${CMAKE_CURRENT_SOURCE_DIR}/protocol/handler_protocol.hpp ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/avr/check_size.cmake
    COMMENT "Building the handler tool firmware (ATmega328P)"
    VERBATIM)
  add_custom_target(handler_tool_firmware ALL DEPENDS ${firmware_elf} ${firmware_hex})
  install(FILES ${firmware_elf} ${firmware_hex} DESTINATION ${CMAKE_INSTALL_DATADIR}/grasp/firmware)
  if(GRASP_BUILD_TESTS)
    add_test(NAME Firmware.FitsItsFlashAndRamBudgets
             COMMAND ${CMAKE_COMMAND} -DSIZE_TOOL=${AVR_SIZE} -DELF=${firmware_elf} -DFLASH_BUDGET=30720 -DRAM_BUDGET=1536
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/handler_tool/avr/check_size.cmake)
  endif()
endif()

# Stand-ins for a real tool on a pty, with one console (sim/README.md): the firmware ELF in simavr, and the same
# logic compiled for the host (the software twin).
add_library(grasp_handler_tool_stand_in STATIC sim/stand_in_console.cpp)
target_include_directories(grasp_handler_tool_stand_in PUBLIC sim handler_tool)
target_link_libraries(grasp_handler_tool_stand_in PUBLIC Threads::Threads)
add_executable(handler-tool-twin twin/twin_main.cpp)
target_link_libraries(handler-tool-twin PRIVATE grasp_handler_tool_stand_in grasp_handler_tool_logic)
add_executable(handler-tool-sim sim/simavr_harness.cpp)
target_link_libraries(handler-tool-sim PRIVATE grasp_handler_tool_stand_in PkgConfig::simavr ${LIBELF_LIBRARY})
install(TARGETS handler-tool-twin handler-tool-sim RUNTIME DESTINATION ${GRASP_LIBEXEC_INSTALL_DIR})
