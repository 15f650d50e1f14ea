add_subdirectory(grasp-plugin-probe)
add_subdirectory(grasp)
add_subdirectory(tracker-sim)
add_subdirectory(graspd)
