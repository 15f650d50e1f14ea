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

}  // namespace
