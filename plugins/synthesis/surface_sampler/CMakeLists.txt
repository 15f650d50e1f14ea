grasp_add_plugin(grasp_synthesis_surface_sampler SOURCES surface_sampler.cpp LINK grasp_geometry)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_synthesis_surface_sampler tests/surface_sampler_test.cpp)
endif()
