# Runs one untrusted operation on a plugin library (a probe, or one conformance check) so that the caller survives
# whatever the plugin does. Lives in libexec/grasp, where the core looks for it.
add_executable(grasp-plugin-probe main.cpp)
target_link_libraries(grasp-plugin-probe PRIVATE grasp_conformance grasp_plugins grasp_util)
set_target_properties(grasp-plugin-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${GRASP_LIBEXEC_INSTALL_DIR})
install(TARGETS grasp-plugin-probe RUNTIME DESTINATION ${GRASP_LIBEXEC_INSTALL_DIR})
