// The files the web GUI draws a scene from (graspd.yaml's gui section, or `grasp view`'s options).
#pragma once

#include <grasp/dataset/registry.hpp>

#include <array>
#include <filesystem>

namespace grasp::web {

struct ViewerScene {
    std::filesystem::path object_model;  // STL, PLY or OBJ; empty: none
    double object_scale = 1.0;           // model units to metres
    std::filesystem::path gripper;       // a gripper description (configs/grippers); empty: drawn from the dataset
    std::filesystem::path robot;         // a robot's URDF, for the selection view; empty: none
    // The gripper's own URDF, drawn at a chosen candidate; its meshes are served from the URDF's package (the folder
    // above the URDF's, as ROS lays packages out). `gripper_urdf_tcp` is the TCP in the URDF's root frame
    // ([x, y, z, qx, qy, qz, qw]).
    std::filesystem::path gripper_urdf;
    std::array<double, 7> gripper_urdf_tcp{0, 0, 0, 0, 0, 0, 1};
    // The gripper types' parameter layouts and DOF joints (web/gripper_drawing.hpp).
    dataset::Registry registry;
};

}  // namespace grasp::web
