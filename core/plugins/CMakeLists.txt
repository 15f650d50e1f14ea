# Plugin libraries: finding, opening (Boost.DLL), probing in a child process, instances behind the C ABI, the
# catalog, and the `<order>_<method>` step maps of pipelines and cascades.
grasp_add_component(plugins
  SOURCES src/candidate_views.cpp src/catalog.cpp src/instance.cpp src/library.cpp src/steps.cpp
  PUBLIC grasp_dataset grasp_util GraspPlanner::sdk nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE grasp_config Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_definitions(grasp_plugins PRIVATE GRASP_PLANNER_VERSION="${PROJECT_VERSION}")
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(plugins SOURCES tests/candidate_views_test.cpp tests/plugin_loading_test.cpp
    LINK grasp_test_support
    DEPENDS grasp-plugin-probe grasp_scoring_euclidean broken_plugins)
endif()
