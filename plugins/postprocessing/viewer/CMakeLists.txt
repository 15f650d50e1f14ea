grasp_add_plugin(grasp_postprocessing_viewer SOURCES viewer.cpp LINK grasp_dataset grasp_interop grasp_util grasp_web)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_postprocessing_viewer tests/viewer_test.cpp)
endif()
