// Finger postures between the dataset standard (DOFs in the registry's order, a pre-grasp opening in metres) and
// the formats that name their joints (moveit_msgs' JointTrajectory, Isaac's cspace maps): what those formats share.
#pragma once

#include "json_fields.hpp"

#include <grasp/dataset/candidate.hpp>
#include <grasp/interop/formats.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace grasp::interop {

// A posture as a file gives it: joint names and positions, in the file's order.
using NamedPositions = std::vector<std::pair<std::string, double>>;

// The name written for the gripper's DOF `index`: the registry's joint, else dof_<index>.
std::string dof_joint_name(const Gripper& gripper, std::size_t index);

// The posture as a candidate's DOFs: in the order of the gripper's DOF joints, each required (refused at `at`, the
// posture's key in the file); in the file's order when the registry names none.
std::vector<double> dofs_of(const NamedPositions& posture, const Gripper& gripper, const JsonFields& fields,
                            const std::string& at);

// The opening of a pre-grasp posture, when a parallel-jaw description maps its finger joint to a width.
std::optional<double> pre_grasp_width_of(const std::vector<double>& pre_grasp_dofs, const Gripper& gripper);

// The finger joint's position at the candidate's pre-grasp opening. A candidate with DOFs whose opening no
// parallel-jaw description maps gets nothing, and a warning once that says what is written `instead`.
std::optional<double> pre_grasp_dof(const dataset::Candidate& candidate, Conversion& conversion,
                                    const std::filesystem::path& file, const std::string& instead);

}  // namespace grasp::interop
