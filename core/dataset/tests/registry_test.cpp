#include <grasp/dataset/io.hpp>
#include <grasp/dataset/registry.hpp>

#include "plugin_harness.hpp"

#include <grasp/sdk/registry.hpp>

#include <gtest/gtest.h>

#include <fstream>

using namespace grasp;
using namespace grasp::dataset;

namespace {

Registry shipped() { return Registry::load(harness::source_dir() / "configs" / "registry.yaml"); }

TEST(Registry, TheShippedRegistryDescribesTheThesisGripper) {
    const Registry registry = shipped();
    ASSERT_NE(registry.gripper(1), nullptr);
    EXPECT_EQ(registry.gripper(1)->name, "parallel_two_finger");
    EXPECT_EQ(registry.parameter_index(1, "pre_grasp_width"), 2u);
    EXPECT_EQ(registry.parameter_index(1, "grasp_width"), 3u);
    EXPECT_EQ(registry.parameter_index(1, "release_width"), 4u);
    EXPECT_FALSE(registry.parameter_index(1, "nonsense"));
    ASSERT_NE(registry.method(2), nullptr);
    EXPECT_EQ(registry.method(2)->name, "mimic");
    EXPECT_EQ(registry.gripper(1)->dof_joints, std::vector<std::string>{"finger_joint"});
    EXPECT_TRUE(registry.gripper(3)->dof_joints.empty());
}

// The SDK's constants are what plugins write into candidates; they must say what the shipped file says.
TEST(Registry, TheSdkConstantsAreTheShippedRegistry) {
    const Registry registry = shipped();
    namespace sdk = grasp::sdk::registry;
    for (const sdk::Entry& method : sdk::method::all) {
        ASSERT_NE(registry.method(method.number), nullptr) << method.name;
        EXPECT_EQ(registry.method(method.number)->name, method.name);
    }
    EXPECT_EQ(registry.methods().size(), std::size(sdk::method::all)) << "a method type the SDK does not name";
    for (const sdk::Entry& gripper : sdk::gripper::all) {
        ASSERT_NE(registry.gripper(gripper.number), nullptr) << gripper.name;
        EXPECT_EQ(registry.gripper(gripper.number)->name, gripper.name);
    }
    EXPECT_EQ(registry.grippers().size(), std::size(sdk::gripper::all)) << "a gripper type the SDK does not name";
    const auto layout_is = [&](int32_t type, const auto& names) {
        const std::vector<GripperParameter>& layout = registry.gripper(type)->parameters;
        ASSERT_EQ(layout.size(), std::size(names)) << registry.gripper(type)->name;
        for (std::size_t i = 0; i < layout.size(); ++i) EXPECT_EQ(layout[i].name, names[i]);
    };
    layout_is(sdk::gripper::parallel_two_finger, sdk::parallel_two_finger::names);
    layout_is(sdk::gripper::pneumatic_two_finger, sdk::pneumatic_two_finger::names);
    layout_is(sdk::gripper::suction_cup, sdk::suction_cup::names);
    EXPECT_TRUE(registry.gripper(sdk::gripper::generic)->parameters.empty());
}

TEST(Registry, ValidationChecksTypesAndParameterLayouts) {
    const Registry registry = shipped();
    Dataset dataset;
    dataset.candidates.push_back(harness::make_candidate({0, 0, 0}));
    EXPECT_TRUE(validate_against_registry(dataset, registry).empty());

    dataset.candidates[0].gripper_parameters = {125, 0.085};
    auto problems = validate_against_registry(dataset, registry);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].key, "candidate_0/gripper/parameters");
    EXPECT_NE(problems[0].message.find("takes 6 parameters"), std::string::npos);
    EXPECT_NE(problems[0].message.find("pre_grasp_width"), std::string::npos);

    dataset.candidates[0].method_type = 4242;
    dataset.candidates[0].gripper_type = 4343;
    problems = validate_against_registry(dataset, registry);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].key, "candidate_0/method/type");
    EXPECT_EQ(problems[1].key, "candidate_0/gripper/type");
}

// graspd took 150,000 DOFs for a one-DOF gripper's manual grasp; validate said nothing of it either.
TEST(Registry, ValidationRefusesMoreDofsThanTheTypesDofJoints) {
    const Registry registry = shipped();
    Dataset dataset;
    dataset.candidates.push_back(harness::make_candidate({0, 0, 0}));
    dataset.candidates[0].dofs = {0.4};
    EXPECT_TRUE(validate_against_registry(dataset, registry).empty()) << "finger_joint";
    dataset.candidates[0].dofs = {0.4, 0.1};
    const auto problems = validate_against_registry(dataset, registry);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].key, "candidate_0/gripper/DOFs");
    EXPECT_NE(problems[0].message.find("has 1 DOF(s), got 2"), std::string::npos) << problems[0].message;
}

TEST(Registry, AUsersFileAddsAndOverridesTypes) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "mine.yaml";
    std::ofstream(file) << "gripper_types:\n  1:\n    name: my_two_finger\n    parameters: [{name: force, unit: N}]\n"
                           "  40:\n    name: magnetic\n";
    Registry registry = shipped();
    registry.merge(Registry::load(file));
    EXPECT_EQ(registry.gripper(1)->name, "my_two_finger");
    EXPECT_EQ(registry.gripper(1)->parameters.size(), 1u);
    EXPECT_EQ(registry.gripper(40)->name, "magnetic");
    EXPECT_NE(registry.method(1), nullptr);
}

TEST(Registry, ErrorsNameFileLineAndKey) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "bad.yaml";
    std::ofstream(file) << "method_types:\n  0: {name: manual}\n  x: {name: broken}\n";
    try {
        Registry::load(file);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        EXPECT_EQ(e.diagnostics()[0].location.line, 3);
        EXPECT_EQ(e.diagnostics()[0].key, "method_types/x");
    }
    std::ofstream(file) << "gripper_types:\n  1: {description: no name}\n";
    EXPECT_THROW(Registry::load(file), InputError);
    std::ofstream(file) << "grippers: {}\n";
    EXPECT_THROW(Registry::load(file), InputError);
    std::ofstream(file) << "gripper_types:\n  1:\n    name: jaws\n    dof_joints: [finger_joint, {a: 1}]\n";
    try {
        Registry::load(file);
        FAIL() << "accepted a joint that is not a name";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostics().at(0).key, "gripper_types/1/dof_joints/1");
        EXPECT_EQ(e.diagnostics().at(0).location.line, 4);
    }
}

// The registry is read by the reader every configuration file kind shares (config::Section): a misspelt key is
// refused, not ignored (a `dof_joint:` left a gripper type without joints), a list used as a key is refused in the
// same words, and every error of the file is said at once.
TEST(Registry, IsReadAsStrictlyAsEveryOtherConfigurationFile) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "mine.yaml";
    const auto refusals = [&](const std::string& text) {
        std::ofstream(file) << text;
        std::vector<std::string> said;
        try {
            Registry::load(file);
        } catch (const InputError& e) {
            for (const Diagnostic& d : e.diagnostics())
                said.push_back(d.key + " @" + std::to_string(d.location.line) + ": " + d.message);
        }
        return said;
    };
    EXPECT_EQ(refusals("gripper_types:\n  7:\n    name: jaws\n    dof_joint: [finger_joint]\n"),
              std::vector<std::string>{"gripper_types/7/dof_joint @4: unknown key (known keys: name, description, "
                                       "parameters, extra_parameters, dof_joints, tcp)"});
    EXPECT_EQ(refusals("method_types:\n  0: {name: manual, descripton: by hand}\n"),
              std::vector<std::string>{"method_types/0/descripton @2: unknown key (known keys: name, description)"});
    EXPECT_EQ(refusals("formats:\n  ? [a]\n  : {posed_by: gripper_base}\n").at(0),
              "formats @2: expected a key's name, not a list or mapping as a key");
    EXPECT_EQ(
        refusals("gripper_types:\n  7: {description: no name}\n  8: {name: jaws, tcp: {approach: +w}}\n"),
        (std::vector<std::string>{"gripper_types/7/name @2: required key is missing",
                                  "gripper_types/8/tcp/approach @3: expected an axis: +x, -x, +y, -y, +z or -z"}));
}

TEST(Registry, SaysWhereEachGripperTypesTcpLiesAndHowEachFormatPosesAGripper) {
    const Registry registry = shipped();
    const TcpFrame& jaw = registry.gripper(1)->tcp;
    EXPECT_EQ(jaw.approach, Eigen::Vector3d::UnitZ());
    ASSERT_TRUE(jaw.closing);
    EXPECT_EQ(*jaw.closing, Eigen::Vector3d::UnitX());
    ASSERT_TRUE(jaw.in_base);
    EXPECT_DOUBLE_EQ(jaw.in_base->position.z(), 0.19);
    // The base's y (the URDF's closing axis) is the TCP's x.
    EXPECT_TRUE((jaw.in_base->orientation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_FALSE(registry.gripper(3)->tcp.closing) << "nothing closes on a suction cup";
    const FormatConvention* graspnet = registry.format("graspnet");
    ASSERT_NE(graspnet, nullptr);
    EXPECT_EQ(graspnet->posed, FormatConvention::Posed::by_grasp_frame);
    EXPECT_EQ(graspnet->approach, Eigen::Vector3d::UnitX());
    EXPECT_EQ(graspnet->closing, Eigen::Vector3d::UnitY());
    ASSERT_NE(registry.format("graspit"), nullptr);
    EXPECT_EQ(registry.format("graspit")->metres_per_unit, 0.001);
    for (const char* name : {"moveit_msgs", "acronym", "isaac_grasp"}) {
        ASSERT_NE(registry.format(name), nullptr) << name;
        EXPECT_EQ(registry.format(name)->posed, FormatConvention::Posed::by_gripper_base) << name;
    }
}

TEST(Registry, ABadAxisTcpOrConventionIsRefusedAtItsKey) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "mine.yaml";
    const auto refusal = [&](const std::string& text) {
        std::ofstream(file) << text;
        try {
            Registry::load(file);
        } catch (const InputError& e) {
            return e.diagnostics().at(0).key + " @" + std::to_string(e.diagnostics().at(0).location.line) + ": " +
                   e.diagnostics().at(0).message;
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refusal("gripper_types:\n  7:\n    name: jaws\n    tcp: {approach: +w}\n"),
              "gripper_types/7/tcp/approach @4: expected an axis: +x, -x, +y, -y, +z or -z");
    EXPECT_EQ(refusal("gripper_types:\n  7:\n    name: jaws\n    tcp: {approach: z, closing: -z}\n"),
              "gripper_types/7/tcp/closing @4: must be perpendicular to approach");
    EXPECT_EQ(refusal("gripper_types:\n  7:\n    name: jaws\n    tcp: {in_base: [0, 0, 1]}\n").substr(0, 31),
              "gripper_types/7/tcp/in_base @4:");
    EXPECT_EQ(refusal("formats:\n  mine: {posed_by: wrist}\n"),
              "formats/mine/posed_by @2: expected gripper_base or grasp_frame, not 'wrist'");
    EXPECT_EQ(refusal("formats:\n  mine: {posed_by: grasp_frame, approach: x}\n"),
              "formats/mine/closing @2: required key is missing");
    EXPECT_EQ(refusal("formats:\n  mine: {posed_by: gripper_base, length_unit_m: 0}\n"),
              "formats/mine/length_unit_m @2: expected a positive number of metres (0.001 for millimetres)");
    EXPECT_EQ(
        refusal("formats:\n  mine: {posed_by: gripper_base, units: mm}\n"),
        "formats/mine/units @2: unknown key (known keys: description, posed_by, approach, closing, length_unit_m)");
}

}  // namespace
