add_executable(tracker-sim main.cpp)
target_link_libraries(tracker-sim PRIVATE grasp_tracker grasp_cli_checks Threads::Threads)
install(TARGETS tracker-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Its control messages' client, for the tests and the demo.
add_library(grasp_tracker_sim_control STATIC sim_control.cpp)
target_include_directories(grasp_tracker_sim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_tracker_sim_control PUBLIC nlohmann_json::nlohmann_json PRIVATE Boost::headers)
