# The sampler is a library of its own so that the benchmark and the tests run it without the ABI.
add_library(grasp_antipodal_sampler STATIC antipodal_sampler.cpp)
set_target_properties(grasp_antipodal_sampler PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(grasp_antipodal_sampler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_antipodal_sampler PUBLIC grasp_geometry grasp_quality grasp_sdk)

grasp_add_plugin(grasp_synthesis_antipodal SOURCES antipodal.cpp LINK grasp_antipodal_sampler)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_synthesis_antipodal tests/antipodal_test.cpp)
  target_link_libraries(grasp_synthesis_antipodal_test PRIVATE grasp_antipodal_sampler grasp_scene)
endif()
