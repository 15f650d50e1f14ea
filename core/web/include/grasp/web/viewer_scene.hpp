// The files the web GUI draws a scene from (graspd.yaml's gui section, or `grasp view`'s options).
#pragma once

#include <filesystem>

namespace grasp::web {

struct ViewerScene {
    std::filesystem::path object_model;  // STL, PLY or OBJ; empty: none
    double object_scale = 1.0;           // model units to metres
    std::filesystem::path gripper;       // a gripper description (configs/grippers); empty: drawn from the dataset
    std::filesystem::path robot;         // a robot's URDF, for the selection view; empty: none
};

}  // namespace grasp::web
