add_executable(tracker-sim main.cpp)
target_link_libraries(tracker-sim PRIVATE grasp_tracker CLI11::CLI11 Threads::Threads)
install(TARGETS tracker-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
