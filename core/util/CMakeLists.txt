# What every component leans on: diagnostics with file:line:key, atomic writes, file texts, the logger set-up,
# the process runners and where the installation lies.
grasp_add_component(util
  SOURCES src/atomic_file.cpp src/child_process.cpp src/diagnostic.cpp src/huge_pages.cpp src/installation.cpp src/json_text.cpp
          src/logging.cpp src/file_text.cpp src/process.cpp src/spawn.cpp src/temporary_folder.cpp src/utf8.cpp
          src/yaml_number.cpp
  PUBLIC spdlog::spdlog Boost::headers nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(util SOURCES tests/atomic_file_test.cpp tests/file_text_test.cpp tests/process_test.cpp
                                 tests/spawn_test.cpp
                           LINK grasp_test_support)
endif()
