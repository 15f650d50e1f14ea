# grasp_add_plugin_test(<plugin target> <test source>...)
#
# A GoogleTest binary for one built-in plugin. It loads the real library file through the core's loader, as the
# hosts do; GRASP_PLUGIN_FILE names it, through the harness (the build folder's path is not in the test's own
# compile line, so every clone compiles it the same and hits ccache).
function(grasp_add_plugin_test plugin)
  set(test ${plugin}_test)
  add_executable(${test} ${ARGN})
  target_link_libraries(${test} PRIVATE grasp_test_support GTest::gtest_main)
  target_compile_definitions(${test} PRIVATE "GRASP_PLUGIN_FILE=grasp::harness::builtin_plugin(\"${plugin}\")")
  add_dependencies(${test} ${plugin})
  gtest_discover_tests(${test} DISCOVERY_MODE PRE_TEST)
endfunction()
