// The numbers behind method/type and gripper/type, and each gripper type's parameter layout, read from YAML
// (configs/registry.yaml, extensible by the user's own files) — never magic numbers in code.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/geometry/pose.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grasp::dataset {

struct MethodType {
    int id = 0;
    std::string name;
    std::string description;
};

struct GripperParameter {
    std::string name;
    std::string unit;
};

// Where a gripper type's TCP lies and how it is turned (docs/formats.md): the TCP axis that approaches the object, the
// one the fingers close along (none for a suction cup), and the TCP in the gripper's base frame, the frame other
// tools pose a gripper by (a URDF's root, MoveIt's end-effector parent link, the body GraspIt! moves).
struct TcpFrame {
    Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();
    std::optional<Eigen::Vector3d> closing;
    std::optional<geometry::Pose> in_base;  // unknown unless the registry or a gripper description says
};

struct GripperType {
    int id = 0;
    std::string name;
    std::string description;
    std::vector<GripperParameter> parameters;  // the layout of gripper/parameters, in order
    bool extra_parameters = false;             // whether trailing vendor-specific values may follow
    // The URDF joint each of a candidate's DOFs sets, in order, for drawing the gripper from its URDF (the thesis'
    // viewer requirement); joints that mimic these follow them.
    std::vector<std::string> dof_joints;
    TcpFrame tcp;
};

// How another tool's grasp files pose a gripper (docs/formats.md): by the gripper's base frame, or by a grasp frame of
// their own with its approach and closing axes at the TCP; and in which length unit.
struct FormatConvention {
    enum class Posed { by_gripper_base, by_grasp_frame };
    std::string name;  // "graspnet"
    std::string description;
    Posed posed = Posed::by_gripper_base;
    Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  // the grasp frame's, when posed by_grasp_frame
    Eigen::Vector3d closing = Eigen::Vector3d::UnitX();
    double metres_per_unit = 1.0;
};

class Registry {
public:
    // Reads a registry file; throws InputError with file, line and key.
    static Registry load(const std::filesystem::path& file);

    // Adds (or overrides, with a later file winning) the types of `other`.
    void merge(const Registry& other);

    const MethodType* method(int id) const;
    const GripperType* gripper(int id) const;
    const FormatConvention* format(const std::string& name) const;
    const std::map<int, MethodType>& methods() const { return methods_; }
    const std::map<int, GripperType>& grippers() const { return grippers_; }

    // The index of parameter `name` in a gripper type's layout.
    std::optional<std::size_t> parameter_index(int gripper_type, const std::string& name) const;

private:
    std::map<int, MethodType> methods_;
    std::map<int, GripperType> grippers_;
    std::map<std::string, FormatConvention> formats_;
};

// A candidate's gripper parameter by the registry's name for it ("pre_grasp_width"), whatever the type's layout;
// nothing when the type has no such parameter or the candidate too few values. Code never indexes the list by slot.
std::optional<double> parameter(const Candidate& candidate, const Registry& registry, const std::string& name);
// Sets it, growing the list to the layout's slot (zeros before it); a type without the parameter is left as it is.
void set_parameter(Candidate& candidate, const Registry& registry, const std::string& name, double value);

// Checks a dataset's registry numbers, gripper parameter layouts and, where the registry names a type's DOF joints,
// that no candidate has more DOFs than those.
std::vector<Diagnostic> validate_against_registry(const Dataset& dataset, const Registry& registry);

}  // namespace grasp::dataset
