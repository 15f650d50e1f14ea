# Option checks every host's command line shares (header-only).
add_library(grasp_cli_checks INTERFACE)
target_include_directories(grasp_cli_checks INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(grasp_cli_checks INTERFACE CLI11::CLI11)
