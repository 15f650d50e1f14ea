# The C ABI headers and the header-only C++ SDK: everything a plugin author builds against.
add_library(grasp_sdk INTERFACE)
add_library(GraspPlanner::sdk ALIAS grasp_sdk)
target_include_directories(grasp_sdk INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(grasp_sdk INTERFACE cxx_std_17)
target_link_libraries(grasp_sdk INTERFACE nlohmann_json::nlohmann_json Eigen3::Eigen)
set_target_properties(grasp_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS grasp_sdk EXPORT GraspPlannerTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(GRASP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
