# Benchmarks: each runs the simple reference method in the same process and prints the ratio. Not run by ctest;
# build/bin/postprocess_bench prints the figures in docs/performance.md.
add_executable(postprocess_bench postprocess_bench.cpp)
target_link_libraries(postprocess_bench PRIVATE grasp_dataset grasp_geometry grasp_plugins grasp_postprocess grasp_util)
add_dependencies(postprocess_bench grasp-plugin-probe grasp_postprocessing_load_candidates grasp_postprocessing_distance_filter
                 grasp_postprocessing_tcp_angle_twin grasp_postprocessing_obj_angle_twin)

add_executable(selection_bench selection_bench.cpp)
target_link_libraries(selection_bench PRIVATE grasp_geometry grasp_selection grasp_util grasp_joints_kinematics grasp_collision_index pcl_common pcl_io pcl_filters)
add_dependencies(selection_bench grasp-plugin-probe grasp_scoring_depth grasp_scoring_tcp_angles grasp_scoring_joints
                 grasp_scoring_workspace grasp_scoring_collision)

add_executable(registration_bench registration_bench.cpp)
target_link_libraries(registration_bench PRIVATE grasp_synthetic_scene grasp_scene)

add_executable(synthesis_bench synthesis_bench.cpp)
target_link_libraries(synthesis_bench PRIVATE grasp_antipodal_sampler grasp_scene)

add_executable(dataset_bench dataset_bench.cpp)
target_link_libraries(dataset_bench PRIVATE grasp_dataset grasp_util)
add_dependencies(dataset_bench grasp)

add_executable(suction_bench suction_bench.cpp)
target_link_libraries(suction_bench PRIVATE grasp_suction_sampler grasp_scene)
target_include_directories(suction_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

add_executable(trial_bench trial_bench.cpp)
target_link_libraries(trial_bench PRIVATE grasp_evaluation grasp_scene)

# The web GUI's dataset viewer in headless Chromium (bench/viewer_fps.mjs): not a program, a target that runs it.
find_program(GRASP_NODE node)
if(GRASP_NODE)
  add_custom_target(viewer_fps
    COMMAND ${CMAKE_COMMAND} -E env GRASP_BIN_DIR=${PROJECT_BINARY_DIR}/bin
            GRASP_WEB_DIR=${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/grasp/web
            GRASP_WEB_MODULES=${PROJECT_BINARY_DIR}/hosts/web-gui/npm/node_modules
            ${GRASP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_fps.mjs
    DEPENDS grasp web_gui
    USES_TERMINAL)
endif()
