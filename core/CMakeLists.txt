# The domain: geometry, datasets, configs, plugin loading and the conformance suite.
add_library(grasp_core
  src/config/json_schema.cpp
  src/config/plugin_config.cpp
  src/config/yaml_file.cpp
  src/conformance/checks.cpp
  src/conformance/runner.cpp
  src/dataset/candidate.cpp
  src/dataset/io.cpp
  src/dataset/registry.cpp
  src/geometry/frame_tree.cpp
  src/geometry/pose.cpp
  src/plugins/candidate_views.cpp
  src/plugins/catalog.cpp
  src/plugins/instance.cpp
  src/plugins/library.cpp
  src/util/atomic_file.cpp
  src/util/diagnostic.cpp
  src/util/installation.cpp
  src/util/logging.cpp
  src/util/process.cpp)
target_include_directories(grasp_core PUBLIC include)
target_compile_definitions(grasp_core PRIVATE GRASP_PLANNER_VERSION="${PROJECT_VERSION}")
target_link_libraries(grasp_core
  PUBLIC GraspPlanner::sdk Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS} Threads::Threads)

if(GRASP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
