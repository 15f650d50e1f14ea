# The kinematics is a static library of its own so its tests (FK against KDL, IK success rates) can call it directly.
add_library(grasp_joints_kinematics STATIC kinematic_chain.cpp ik_solver.cpp)
set_target_properties(grasp_joints_kinematics PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(grasp_joints_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_joints_kinematics PUBLIC grasp_robot_kinematics)

grasp_add_plugin(grasp_scoring_joints SOURCES joints.cpp LINK grasp_joints_kinematics grasp_geometry)
if(GRASP_BUILD_TESTS)
  grasp_add_plugin_test(grasp_scoring_joints tests/joints_test.cpp)
  target_link_libraries(grasp_scoring_joints_test PRIVATE grasp_joints_kinematics)
endif()
