add_executable(grasp main.cpp dataset_commands.cpp plugin_commands.cpp postprocess_command.cpp select_command.cpp)
target_link_libraries(grasp PRIVATE grasp_core grasp_scene CLI11::CLI11)
target_compile_definitions(grasp PRIVATE GRASP_PLANNER_VERSION="${PROJECT_VERSION}")
install(TARGETS grasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
