# Helpers shared by the core, plugin and integration tests: where the built binaries are, and thin drivers for
# plugin instances.
add_library(grasp_test_support STATIC plugin_harness.cpp)
target_include_directories(grasp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_test_support PUBLIC grasp_dataset grasp_plugins grasp_util GTest::gtest)
# Private: the paths reach tests through the harness's functions, so that test sources compile the same in any
# clone (and hit ccache).
target_compile_definitions(grasp_test_support PRIVATE
  GRASP_BUILD_DIR="${PROJECT_BINARY_DIR}"
  GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASP_BROKEN_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/broken_plugins"
  GRASP_FIXTURE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/fixture_plugins")
