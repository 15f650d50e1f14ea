# grasp_add_component(<name> SOURCES <files>... [PUBLIC <libraries>...] [PRIVATE <libraries>...])
#
# One component of core/: the static library grasp_<name> from core/<name>/src, whose headers are
# core/<name>/include/grasp/<name>/. Only a component's own headers are on its include path, so it can include a
# neighbour's header only by linking that neighbour: the link graph is the include graph. PUBLIC is for what the
# component's headers need, PRIVATE for what its sources need.
function(grasp_add_component name)
  cmake_parse_arguments(COMPONENT "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(grasp_${name} STATIC ${COMPONENT_SOURCES})
  target_include_directories(grasp_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(grasp_${name} PUBLIC ${COMPONENT_PUBLIC} PRIVATE ${COMPONENT_PRIVATE})
endfunction()

# grasp_add_component_test(<name> SOURCES <files>... [LINK <libraries>...] [DEPENDS <targets>...])
#
# The component's GoogleTest binary, <name>_tests, from core/<name>/tests. DEPENDS names the built plugins and
# helpers the tests open at run time, so that building the test builds them.
function(grasp_add_component_test name)
  cmake_parse_arguments(TEST "" "" "SOURCES;LINK;DEPENDS" ${ARGN})
  add_executable(${name}_tests ${TEST_SOURCES})
  target_link_libraries(${name}_tests PRIVATE grasp_${name} ${TEST_LINK} GTest::gtest_main)
  if(TEST_DEPENDS)
    add_dependencies(${name}_tests ${TEST_DEPENDS})
  endif()
  gtest_discover_tests(${name}_tests DISCOVERY_MODE PRE_TEST)
endfunction()
