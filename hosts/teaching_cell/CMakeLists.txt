# The teaching cell: graspd, the tool's stand-ins and the tracker's port, driven by `grasp demo` and by the
# end-to-end tests alike.
add_library(grasp_teaching_cell STATIC teaching_cell.cpp tool_stand_in.cpp)
target_include_directories(grasp_teaching_cell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_teaching_cell PUBLIC grasp_daemon grasp_util grasp_handler_tool_stand_in
                      grasp_handler_tool_logic nlohmann_json::nlohmann_json PRIVATE grasp_tracker_sim_control Boost::headers)
