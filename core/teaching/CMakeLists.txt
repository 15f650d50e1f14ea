# The teaching journal: every taught grasp on disk (fsync) before the operator hears "saved", resumable after a
# crash.
grasp_add_component(teaching
  SOURCES src/journal.cpp
  PUBLIC grasp_dataset grasp_util nlohmann_json::nlohmann_json
  PRIVATE grasp_geometry)
if(GRASP_BUILD_TESTS)
  add_executable(journal_writer tests/journal_writer.cpp)
  target_link_libraries(journal_writer PRIVATE grasp_teaching)
  grasp_add_component_test(teaching SOURCES tests/journal_test.cpp LINK grasp_test_support DEPENDS journal_writer)
  target_compile_definitions(teaching_tests PRIVATE GRASP_JOURNAL_WRITER="$<TARGET_FILE:journal_writer>")
endif()
