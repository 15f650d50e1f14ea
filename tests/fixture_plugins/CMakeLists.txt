# Plugins that behave, built only for tests of the engines that call them.
set(GRASP_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
grasp_add_plugin(fixture_expensive_hash SOURCES expensive_hash.cpp NO_INSTALL)
