cmake_minimum_required(VERSION 3.22)
project(GraspPlanner VERSION 0.1.0 DESCRIPTION "Adaptive Grasp Planner" LANGUAGES C CXX)

option(GRASP_BUILD_TESTS "Build the tests, test plugins and conformance fixtures" ON)
option(GRASP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASP_WERROR "Treat warnings as errors" OFF)
option(GRASP_FUZZ "Instrument everything for libFuzzer (clang) and add the fuzzers target (tests/fuzz)" OFF)
option(GRASP_BUILD_BENCHMARKS "Build the benchmarks (bench/); the sanitizer tree, which runs none, leaves them out" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Never add -march=native or other SIMD flags: code that shares Eigen/PCL objects must match Debian's build of
# PCL, or Eigen's alignment differs and PCL silently returns wrong results.
add_compile_options(-Wall -Wextra -Wpedantic)
if(GRASP_WERROR)
  add_compile_options(-Werror)
endif()
if(GRASP_SANITIZE OR GRASP_FUZZ)
  # The sanitizer and fuzzing trees find faults; they are not measured. -O1 keeps ASan's reports exact and, with line
  # tables (-g1) for a report's stack, halves the compile time of -O2 -g under the sanitizers (registry.cpp: 35 s to
  # 16 s): full debug information for PCL's, Eigen's and Beast's templates was most of what these trees compiled.
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
endif()
if(GRASP_FUZZ)
  # Coverage for libFuzzer in every component a fuzzer links, with the sanitizers that turn bugs into crashes.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as under GRASP_SANITIZE, below
endif()
if(GRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (<regex>, std::function) once sanitizers
  # instrument the code; the same sources are warning-free in the normal build, which keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  # Debian's PCL assumes malloc is 16-byte aligned and frees clouds with free(); under AddressSanitizer Eigen drops
  # that assumption and frees through its own header, so a cloud one side allocates the other frees wrongly. Every
  # translation unit makes PCL's assumption (ASan's malloc is 16-byte aligned on x86-64): one setting per binary,
  # or the linker mixes the two versions of the same template.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

include(GNUInstallDirs)
# The build tree has the install layout, so that hosts find plugins and helpers relative to themselves in both.
set(GRASP_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/grasp/plugins)
set(GRASP_LIBEXEC_INSTALL_DIR ${CMAKE_INSTALL_LIBEXECDIR}/grasp)
set(GRASP_CONFIGS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/grasp/configs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(GRASP_PLUGIN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${GRASP_PLUGIN_INSTALL_DIR})
set(GRASP_BUILD_CONFIGS_DIR ${PROJECT_BINARY_DIR}/${GRASP_CONFIGS_INSTALL_DIR})

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
# Robot kinematics for the joints heuristic: URDF parsing (urdfdom), the URDF-to-KDL tree (kdl_parser) and KDL.
# Debian's kdl_parser.pc requires ROS packages, so its library and header are found directly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_library(KDL_PARSER_LIBRARY NAMES kdl_parser REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
# Point clouds: PCD/PLY input and voxel filtering (the collision heuristic, the CLI's --cloud); features, RANSAC
# and ICP for object_registration.
find_package(PCL 1.12 REQUIRED COMPONENTS common io filters features kdtree registration sample_consensus search segmentation)
# Convex hulls of grasp wrench spaces (force closure, Ferrari–Canny ε) for synthesis.
find_package(Qhull REQUIRED)
# Object models (PLY, STL, OBJ, COLLADA) for the heuristics that use the object's shape.
find_package(assimp REQUIRED)
# Rigid-body physics for grasp trials (docs/evaluation.md): MuJoCo 2.2.2 from Debian.
find_package(mujoco 2.2 REQUIRED)
# Other tools' grasp files (core/interop): GraspIt! world XML (tinyxml2, which urdfdom already brings) and ACRONYM's
# HDF5 files (the HDF5 C library, serial build).
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
find_package(HDF5 REQUIRED COMPONENTS C)
# The handler tool's serial port (LibSerial) and, for its end-to-end tests, the AVR simulator (simavr, libelf).
pkg_check_modules(libserial REQUIRED IMPORTED_TARGET libserial)
pkg_check_modules(simavr REQUIRED IMPORTED_TARGET simavr)
find_library(LIBELF_LIBRARY NAMES elf REQUIRED)
add_library(grasp_robot_kinematics INTERFACE)
target_include_directories(grasp_robot_kinematics SYSTEM INTERFACE ${KDL_PARSER_INCLUDE_DIR})
target_link_libraries(grasp_robot_kinematics INTERFACE ${KDL_PARSER_LIBRARY} PkgConfig::URDFDOM PkgConfig::OROCOS_KDL Eigen3::Eigen)

if(GRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(cmake/GraspTesting.cmake)
endif()

set(GRASP_PLUGIN_VERSION_SCRIPT ${PROJECT_SOURCE_DIR}/plugin_api/plugin.map)
include(cmake/GraspPlugin.cmake)

add_subdirectory(plugin_api)
add_subdirectory(core)
if(GRASP_BUILD_TESTS)
  add_subdirectory(tests/support)
endif()
add_subdirectory(hosts)
add_subdirectory(plugins)
add_subdirectory(firmware)
# What the run command needs and nothing more (scripts/run.sh builds only this target): the hosts, their helpers,
# every plugin that is installed and the firmware; not the tests and benchmarks.
get_property(installed_plugins GLOBAL PROPERTY GRASP_INSTALLED_PLUGINS)
add_custom_target(grasp_runtime)
add_dependencies(grasp_runtime grasp grasp-demo graspd tracker-sim grasp-plugin-probe handler-tool-twin handler-tool-sim web_gui
                 ${installed_plugins})
if(GRASP_BUILD_FIRMWARE)
  add_dependencies(grasp_runtime handler_tool_firmware)
endif()
if(GRASP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GRASP_BUILD_TESTS AND GRASP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(GRASP_BUILD_TESTS OR GRASP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Configs are copied into the build tree's share/ so the built binaries find them as installed ones do.
file(COPY configs/ DESTINATION ${GRASP_BUILD_CONFIGS_DIR})
install(DIRECTORY configs/ DESTINATION ${GRASP_CONFIGS_INSTALL_DIR})

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/GraspPlannerConfig.cmake.in ${PROJECT_BINARY_DIR}/GraspPlannerConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/GraspPlanner)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/GraspPlannerConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/GraspPlannerConfig.cmake ${PROJECT_BINARY_DIR}/GraspPlannerConfigVersion.cmake
              cmake/GraspPlugin.cmake plugin_api/plugin.map
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/GraspPlanner)
install(EXPORT GraspPlannerTargets NAMESPACE GraspPlanner:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/GraspPlanner)
