# The pipeline is a library of its own so that its tests and the scene generator run it without the ABI.
set(pcl_registration_libraries pcl_common pcl_features pcl_filters pcl_kdtree pcl_registration pcl_sample_consensus
    pcl_search pcl_segmentation)
add_library(grasp_object_registration STATIC registration.cpp model_views.cpp)
set_target_properties(grasp_object_registration PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(grasp_object_registration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_object_registration PUBLIC Eigen3::Eigen ${pcl_registration_libraries})
# GCC 12 reports a false -Warray-bounds inside Eigen's Umeyama (an SSE load of a 3-vector) once PCL's ICP
# instantiates it; the warning stays on for everything else.
set_source_files_properties(registration.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)

grasp_add_plugin(grasp_localisation_object_registration SOURCES object_registration.cpp
                 LINK grasp_object_registration grasp_scene grasp_geometry Threads::Threads)

# Synthetic camera scenes with a known pose: the tests' ground truth and the generator of the demo's scene.
add_library(grasp_synthetic_scene STATIC synthetic_scene.cpp)
target_link_libraries(grasp_synthetic_scene PUBLIC grasp_object_registration)
add_executable(make-registration-scene tools/make_registration_scene.cpp)
target_link_libraries(make-registration-scene PRIVATE grasp_synthetic_scene grasp_scene pcl_io CLI11::CLI11)

if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_localisation_object_registration tests/registration_test.cpp
                        tests/object_registration_test.cpp)
  target_link_libraries(grasp_localisation_object_registration_test PRIVATE grasp_synthetic_scene grasp_scene grasp_config pcl_io)
endif()
