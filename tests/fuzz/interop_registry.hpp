// The registry the grasp-file fuzz targets convert with: the shipped conventions of every format and the parallel
// jaw's TCP, so that every transform runs. Written once per process into the scratch folder.
#pragma once

#include "scratch_folder.hpp"

#include <grasp/dataset/registry.hpp>

#include <fstream>

namespace grasp::fuzz {

inline const dataset::Registry& interop_registry() {
    static const dataset::Registry loaded = [] {
        const std::filesystem::path file = scratch_folder() / "registry.yaml";
        std::ofstream(file) << "gripper_types:\n  0: {name: generic}\n  1:\n    name: parallel_two_finger\n"
                               "    dof_joints: [finger_joint]\n"
                               "    tcp: {approach: +z, closing: +x, in_base: [0, 0, 0.19, 0, 0, 0.7071, 0.7071]}\n"
                               "formats:\n  moveit_msgs: {posed_by: gripper_base}\n"
                               "  graspit: {posed_by: gripper_base, length_unit_m: 0.001}\n"
                               "  acronym: {posed_by: gripper_base}\n"
                               "  graspnet: {posed_by: grasp_frame, approach: +x, closing: +y}\n"
                               "  isaac_grasp: {posed_by: gripper_base}\n";
        return dataset::Registry::load(file);
    }();
    return loaded;
}

}  // namespace grasp::fuzz
