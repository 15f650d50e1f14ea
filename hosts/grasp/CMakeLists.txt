add_executable(grasp main.cpp dataset_commands.cpp demo_command.cpp plugin_commands.cpp postprocess_command.cpp
               select_command.cpp synth_command.cpp)
target_link_libraries(grasp PRIVATE grasp_conformance grasp_daemon grasp_dataset grasp_plugins grasp_postprocess
                      grasp_scene grasp_selection grasp_synthesis grasp_util grasp_handler_tool_bench_console
                      grasp_handler_tool_logic CLI11::CLI11)
target_compile_definitions(grasp PRIVATE GRASP_PLANNER_VERSION="${PROJECT_VERSION}")
# The demo runs these; they are built with grasp.
add_dependencies(grasp graspd tracker-sim handler-tool-twin handler-tool-sim)
install(TARGETS grasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
