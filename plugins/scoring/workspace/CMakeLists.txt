grasp_add_plugin(grasp_scoring_workspace SOURCES workspace.cpp LINK grasp_geometry)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_scoring_workspace tests/workspace_test.cpp)
endif()
