add_executable(graspd main.cpp)
target_link_libraries(graspd PRIVATE grasp_daemon grasp_plugins grasp_util CLI11::CLI11)
install(TARGETS graspd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
