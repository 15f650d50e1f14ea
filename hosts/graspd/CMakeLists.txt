add_executable(graspd main.cpp)
target_link_libraries(graspd PRIVATE grasp_daemon grasp_plugins grasp_util grasp_cli_checks)
install(TARGETS graspd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
