#include "postures.hpp"

#include "frames.hpp"

#include <algorithm>

namespace grasp::interop {

std::string dof_joint_name(const Gripper& gripper, std::size_t index) {
    return index < gripper.dof_joints.size() ? gripper.dof_joints[index] : "dof_" + std::to_string(index);
}

std::vector<double> dofs_of(const NamedPositions& posture, const Gripper& gripper, const JsonFields& fields,
                            const std::string& at) {
    std::vector<double> values;
    if (gripper.dof_joints.empty()) {
        for (const auto& [joint, position] : posture) values.push_back(position);
        return values;
    }
    for (const std::string& joint : gripper.dof_joints) {
        const auto found =
            std::find_if(posture.begin(), posture.end(), [&](const auto& p) { return p.first == joint; });
        if (found == posture.end()) fields.refuse(at, "no position for " + joint + ", the joint of the gripper's DOF");
        values.push_back(found->second);
    }
    return values;
}

std::optional<double> pre_grasp_width_of(const std::vector<double>& pre_grasp_dofs, const Gripper& gripper) {
    if (pre_grasp_dofs.empty() || !gripper.jaw) return std::nullopt;
    return gripper.jaw->width_for_dof(pre_grasp_dofs[0]);
}

std::optional<double> pre_grasp_dof(const dataset::Candidate& candidate, Conversion& conversion,
                                    const std::filesystem::path& file, const std::string& instead) {
    if (candidate.dofs.empty()) return std::nullopt;
    const std::optional<double> width = parameter(candidate, conversion.registry, "pre_grasp_width");
    const auto& jaw = conversion.gripper.jaw;
    const std::optional<double> dof = jaw && width ? jaw->dof_for_width(*width) : std::nullopt;
    if (!dof) {
        warn_default(
            conversion, file, candidate.id,
            "no parallel-jaw description (--gripper) maps the pre-grasp opening to a finger joint: " + instead);
    }
    return dof;
}

}  // namespace grasp::interop
