# The post-processing pipeline engine: a pipeline file's steps, each a post-processing plugin, run in order.
grasp_add_component(postprocess
  SOURCES src/pipeline.cpp
  PUBLIC grasp_dataset grasp_plugins spdlog::spdlog
  PRIVATE grasp_config grasp_util)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(postprocess SOURCES tests/pipeline_test.cpp
    LINK grasp_test_support
    DEPENDS grasp-plugin-probe grasp_postprocessing_load_candidates grasp_postprocessing_distance_filter
            grasp_postprocessing_obj_angle_twin grasp_postprocessing_tcp_angle_twin)
endif()
