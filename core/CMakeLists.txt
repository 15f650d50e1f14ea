# Poses, ZYX angles, pose averaging, the frame tree and mesh ray casting: Eigen (and header-only nlohmann-json),
# so built-in plugins may link it too.
add_library(grasp_geometry STATIC src/geometry/frame_tree.cpp src/geometry/pose.cpp src/geometry/pose_average.cpp
            src/geometry/pose_json.cpp src/geometry/mesh_bvh.cpp src/geometry/mesh_surface.cpp)
target_include_directories(grasp_geometry PUBLIC include)
target_link_libraries(grasp_geometry PUBLIC Eigen3::Eigen GraspPlanner::sdk nlohmann_json::nlohmann_json)

# The domain: datasets, configs, plugin loading, the pipeline and the conformance suite.
add_library(grasp_core
  src/config/json_schema.cpp
  src/config/plugin_config.cpp
  src/config/yaml_file.cpp
  src/conformance/checks.cpp
  src/conformance/runner.cpp
  src/dataset/candidate.cpp
  src/dataset/fast_yaml.cpp
  src/dataset/io.cpp
  src/dataset/registry.cpp
  src/plugins/candidate_views.cpp
  src/plugins/catalog.cpp
  src/plugins/instance.cpp
  src/plugins/library.cpp
  src/plugins/steps.cpp
  src/postprocess/pipeline.cpp
  src/selection/selector.cpp
  src/teaching/journal.cpp
  src/util/atomic_file.cpp
  src/util/child_process.cpp
  src/util/diagnostic.cpp
  src/util/huge_pages.cpp
  src/util/installation.cpp
  src/util/logging.cpp
  src/util/mapped_file.cpp
  src/util/process.cpp)
target_include_directories(grasp_core PUBLIC include)
target_compile_definitions(grasp_core PRIVATE GRASP_PLANNER_VERSION="${PROJECT_VERSION}")
target_link_libraries(grasp_core
  PUBLIC grasp_geometry GraspPlanner::sdk Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS} Threads::Threads)

# The stereo tracker's wire protocol, shared by the stereo_tracker_tcp plugin and tracker-sim.
add_library(grasp_tracker_protocol STATIC src/tracker/tracker_protocol.cpp)
target_include_directories(grasp_tracker_protocol PUBLIC include)
target_link_libraries(grasp_tracker_protocol PUBLIC grasp_geometry nlohmann_json::nlohmann_json)

# Scene files for selection requests (point clouds through PCL, models through assimp), apart from grasp_core so
# that only the hosts that read them pay for PCL.
add_library(grasp_scene STATIC src/scene/scene_files.cpp)
target_include_directories(grasp_scene PUBLIC include)
target_link_libraries(grasp_scene PUBLIC GraspPlanner::sdk PRIVATE grasp_core pcl_common pcl_io assimp::assimp)

# The host's end of the handler tool's link (the protocol codec is shared with the firmware) and LibSerial for the
# port, apart from grasp_core so that only the daemon and the tool's tests pay for them.
add_library(grasp_tool_link STATIC src/tool_link/host_link.cpp src/tool_link/serial_tool.cpp)
target_include_directories(grasp_tool_link PUBLIC include)
target_link_libraries(grasp_tool_link PUBLIC grasp_handler_protocol PRIVATE PkgConfig::libserial)

# graspd's engine: the teaching session, the tool link, the localisers and the HTTP API on one Asio event loop.
add_library(grasp_daemon STATIC src/daemon/config.cpp src/daemon/daemon.cpp src/daemon/http_api.cpp
            src/daemon/http_client.cpp src/daemon/event_hub.cpp)
target_include_directories(grasp_daemon PUBLIC include)
target_link_libraries(grasp_daemon PUBLIC grasp_core PRIVATE grasp_tool_link Threads::Threads)

if(GRASP_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Grasp quality for synthesis: friction cones, contact wrenches, force closure, Ferrari–Canny ε and hull volume
# through qhull, robust quality.
add_library(grasp_quality STATIC src/quality/grasp_quality.cpp)
target_include_directories(grasp_quality PUBLIC include)
target_link_libraries(grasp_quality PUBLIC Eigen3::Eigen PRIVATE Qhull::qhull_r)

# Synthesis jobs (`grasp synth`): the job file, the mesh, the plugin run.
add_library(grasp_synthesis STATIC src/synthesis/synthesis_job.cpp)
target_include_directories(grasp_synthesis PUBLIC include)
target_link_libraries(grasp_synthesis PUBLIC grasp_core PRIVATE grasp_scene)
