# Benchmarks: each runs the simple reference method in the same process and prints the ratio. Not run by ctest;
# build/bin/postprocess_bench prints the figures in docs/performance.md.
add_executable(postprocess_bench postprocess_bench.cpp)
target_link_libraries(postprocess_bench PRIVATE grasp_core)
add_dependencies(postprocess_bench grasp-plugin-probe grasp_postprocessing_load_candidates grasp_postprocessing_distance_filter
                 grasp_postprocessing_tcp_angle_twin grasp_postprocessing_obj_angle_twin)
