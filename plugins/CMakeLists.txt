# Built-in plugins: each folder is one plugin with its own sources, README and tests.
add_subdirectory(localisation/static_pose)
add_subdirectory(postprocessing/distance_filter)
add_subdirectory(postprocessing/load_candidates)
add_subdirectory(postprocessing/obj_angle_twin)
add_subdirectory(postprocessing/tcp_angle_twin)
add_subdirectory(scoring/euclidean)
add_subdirectory(synthesis/surface_sampler)
