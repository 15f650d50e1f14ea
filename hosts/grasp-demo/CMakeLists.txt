add_executable(grasp-demo main.cpp)
target_link_libraries(grasp-demo PRIVATE grasp_teaching_cell grasp_dataset grasp_util grasp_cli_checks Eigen3::Eigen)
# The demo runs these; they are built with it.
add_dependencies(grasp-demo grasp graspd tracker-sim handler-tool-twin handler-tool-sim)
install(TARGETS grasp-demo RUNTIME DESTINATION ${GRASP_LIBEXEC_INSTALL_DIR})
