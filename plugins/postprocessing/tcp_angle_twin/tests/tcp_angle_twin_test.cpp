#include <grasp/dataset/io.hpp>
#include <grasp/geometry/pose.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

using namespace grasp;

namespace {

std::vector<dataset::Candidate> two_candidates() {
    auto a = harness::make_candidate({0.1, 0, 0});
    auto b = harness::make_candidate({0, 0.2, 0}, geometry::from_zyx({0.3, -0.2, 1.0}));
    b.id = "candidate_1";
    b.extras.push_back({"", "quality", YAML::Node("0.9")});
    return {a, b};
}

TEST(TcpAngleTwin, TheDefaultIsTheMirrorTwinAboutTheApproachAxis) {
    const auto result = harness::process(*harness::make_instance(GRASP_PLUGIN_FILE), two_candidates());
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    ASSERT_EQ(result.candidates.size(), 4u);
    EXPECT_EQ(result.candidates[0].id, "candidate_0");
    EXPECT_EQ(result.candidates[1].id, "candidate_1");
    EXPECT_EQ(result.candidates[2].id, "candidate_2");
    EXPECT_EQ(result.candidates[3].id, "candidate_3");
    // Identity turned 180° about z is the quaternion (0, 0, 1, 0) up to sign.
    const Eigen::Quaterniond twin = result.candidates[2].pose.orientation;
    EXPECT_NEAR(std::abs(twin.z()), 1.0, 1e-12);
    EXPECT_EQ(result.candidates[2].pose.position, result.candidates[0].pose.position);
}

TEST(TcpAngleTwin, RotatesAboutTheCandidatesOwnAxes) {
    const auto input = two_candidates();
    const auto result =
        harness::process(*harness::make_instance(GRASP_PLUGIN_FILE, {{"Rz", 90}, {"Ry", 30}, {"Rx", -45}}), input);
    ASSERT_EQ(result.candidates.size(), 4u);
    const Eigen::Matrix3d twist =
        geometry::from_zyx(
            {geometry::degrees_to_radians(-45), geometry::degrees_to_radians(30), geometry::degrees_to_radians(90)})
            .toRotationMatrix();
    const Eigen::Matrix3d expected = input[1].pose.orientation.toRotationMatrix() * twist;
    EXPECT_TRUE(result.candidates[3].pose.orientation.toRotationMatrix().isApprox(expected, 1e-12));
    // The twin's approach axis (TCP z) is the original's turned about the original's own axes.
    const Eigen::Vector3d original_z = input[1].pose.orientation * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d twin_z = result.candidates[3].pose.orientation * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(original_z.dot(twin_z),
                std::cos(geometry::degrees_to_radians(30)) * std::cos(geometry::degrees_to_radians(-45)), 1e-12);
}

TEST(TcpAngleTwin, ReplicasKeepGripperDataAndUnknownKeys) {
    const auto result = harness::process(*harness::make_instance(GRASP_PLUGIN_FILE), two_candidates());
    const dataset::Candidate& twin = result.candidates[3];
    EXPECT_EQ(twin.gripper_parameters, two_candidates()[1].gripper_parameters);
    EXPECT_EQ(twin.dofs, two_candidates()[1].dofs);
    ASSERT_EQ(twin.extras.size(), 1u);
    EXPECT_EQ(twin.extras[0].key, "quality");
}

TEST(TcpAngleTwin, FourQuarterTurnsComeBackToTheStart) {
    auto candidates = two_candidates();
    const auto step = harness::make_instance(GRASP_PLUGIN_FILE, {{"Rz", 90}});
    for (int turn = 0; turn < 4; ++turn) {
        auto result = harness::process(*step, candidates);
        // Keep only the replicas, renamed back, for the next turn.
        candidates.assign(result.candidates.begin() + 2, result.candidates.end());
        candidates[0].id = "candidate_0";
        candidates[1].id = "candidate_1";
    }
    const auto original = two_candidates();
    for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(std::abs(candidates[i].pose.orientation.dot(original[i].pose.orientation)), 1.0, 1e-12);
    }
}

TEST(TcpAngleTwin, RefusesNonNumericAngles) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"Rz", "half"}}), plugins::PluginError);
}

}  // namespace
