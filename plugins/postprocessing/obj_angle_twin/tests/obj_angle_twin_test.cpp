#include <grasp/geometry/pose.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

using namespace grasp;

namespace {

std::vector<dataset::Candidate> one_at(const Eigen::Vector3d& position, const std::string& frame = "") {
    auto c = harness::make_candidate(position, geometry::from_zyx({0.2, -0.4, 0.1}), frame);
    c.extras.push_back({"gripper", "tip", YAML::Node("soft")});
    return {c};
}

harness::ProcessedDataset twin(const nlohmann::json& config, const std::vector<dataset::Candidate>& input) {
    return harness::process(*harness::make_instance(GRASP_PLUGIN_FILE, config), input);
}

TEST(ObjAngleTwin, PositiveAzimuthTurnsCounterClockwiseAboutZ) {
    const auto input = one_at({0.1, 0, 0.05});
    const auto result = twin({{"azimuth", 90}, {"polar", 0}}, input);
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    ASSERT_EQ(result.candidates.size(), 2u);
    EXPECT_TRUE(result.candidates[1].pose.position.isApprox(Eigen::Vector3d(0, 0.1, 0.05), 1e-12));
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                     input[0].pose.orientation.toRotationMatrix();
    EXPECT_TRUE(result.candidates[1].pose.orientation.toRotationMatrix().isApprox(expected, 1e-12));
    EXPECT_EQ(result.candidates[1].extras.size(), 1u) << "unknown keys are kept";
    EXPECT_EQ(result.candidates[1].gripper_parameters, input[0].gripper_parameters);
}

TEST(ObjAngleTwin, PolarTurnsAboutXBeforeTheAzimuth) {
    const auto result = twin({{"azimuth", 90}, {"polar", 90}}, one_at({0, 0.1, 0}));
    // Rx(90°) takes +y to +z; Rz(90°) leaves +z alone.
    EXPECT_TRUE(result.candidates[1].pose.position.isApprox(Eigen::Vector3d(0, 0, 0.1), 1e-12));
}

TEST(ObjAngleTwin, ReplicasAreMultiplesOfTheTurnInBlocks) {
    auto input = one_at({0.1, 0, 0});
    auto second = harness::make_candidate({0.2, 0, 0});
    second.id = "candidate_1";
    input.push_back(second);
    const auto result = twin({{"azimuth", 60}, {"replicas", 6}}, input);
    ASSERT_EQ(result.candidates.size(), 12u);
    for (int k = 1; k < 6; ++k) {
        const double angle = geometry::degrees_to_radians(60.0 * k);
        EXPECT_TRUE(result.candidates[2 * k].pose.position.isApprox(
            0.1 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0), 1e-12));
        EXPECT_TRUE(result.candidates[2 * k + 1].pose.position.isApprox(
            0.2 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0), 1e-12));
    }
    EXPECT_EQ(result.candidates[11].id, "candidate_11");
}

TEST(ObjAngleTwin, NApplicationsOfAnNthTurnReturnEachCandidateToItself) {
    for (const char* axis : {"azimuth", "polar"}) {
        for (int n : {2, 3, 5, 8, 12}) {
            const auto original = one_at({0.07, -0.03, 0.02});
            std::vector<dataset::Candidate> current = original;
            nlohmann::json config{{"azimuth", 0}, {"polar", 0}};
            config[axis] = 360.0 / n;
            const auto step = harness::make_instance(GRASP_PLUGIN_FILE, config);
            for (int i = 0; i < n; ++i) {
                auto result = harness::process(*step, current);
                current = {result.candidates.at(1)};
                current[0].id = "candidate_0";
            }
            EXPECT_TRUE(current[0].pose.position.isApprox(original[0].pose.position, 1e-12)) << n;
            EXPECT_NEAR(std::abs(current[0].pose.orientation.dot(original[0].pose.orientation)), 1.0, 1e-12) << n;
        }
    }
}

TEST(ObjAngleTwin, CandidatesInOtherFramesAreNotReplicated) {
    const auto result = twin({{"azimuth", 90}}, one_at({0.1, 0, 0}, "tray"));
    EXPECT_EQ(result.candidates.size(), 1u);
}

TEST(ObjAngleTwin, RefusesBadReplicaCounts) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"replicas", 1}}), plugins::PluginError);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"azimuth", "north"}}), plugins::PluginError);
}

}  // namespace
