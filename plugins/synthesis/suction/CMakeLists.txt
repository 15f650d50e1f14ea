# The sampler is a library of its own so that the tests run it without the ABI.
add_library(grasp_suction_sampler STATIC suction_sampler.cpp)
set_target_properties(grasp_suction_sampler PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(grasp_suction_sampler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_suction_sampler PUBLIC grasp_geometry grasp_sdk)

grasp_add_plugin(grasp_synthesis_suction SOURCES suction.cpp LINK grasp_suction_sampler)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_synthesis_suction tests/suction_test.cpp)
  target_link_libraries(grasp_synthesis_suction_test PRIVATE grasp_suction_sampler)
endif()
