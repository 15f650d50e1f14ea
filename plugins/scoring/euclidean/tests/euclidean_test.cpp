#include "plugin_harness.hpp"

#include <grasp/sdk/scoring.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace grasp;
using harness::make_candidate;

namespace {

const auto identity = Eigen::Quaterniond::Identity();

std::unique_ptr<plugins::PluginInstance> scorer(const nlohmann::json& config = nlohmann::json::object()) {
    return harness::make_instance(GRASP_PLUGIN_FILE, config);
}

// Object at (1, 0, 0) turned 90° about z; TCP at (1, 0, 0.5).
grasp_scoring_context context() {
    return harness::make_context({{1, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))},
                                 {{1, 0, 0.5}, identity});
}

TEST(Euclidean, CostIsTheWorldDistanceFromTheTcpOverTheWeight) {
    // (0.3, 0, 0) in the object frame is (1, 0.3, 0) in the world: distance sqrt(0.09 + 0.25).
    const auto result = harness::score(*scorer({{"weight", 2}}), context(), {make_candidate({0.3, 0, 0})});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_NEAR(result.costs[0], std::sqrt(0.34) / 2.0, 1e-12);
    EXPECT_EQ(result.verdicts[0], GRASP_VERDICT_KEEP);
}

TEST(Euclidean, TheThresholdDiscardsAndZeroTurnsItOff) {
    const std::vector<dataset::Candidate> candidates{make_candidate({0, 0, 0.4}), make_candidate({0, 0, -0.2})};
    const auto limited = harness::score(*scorer({{"distance_threshold", 0.5}}), context(), candidates);
    EXPECT_EQ(limited.verdicts[0], GRASP_VERDICT_KEEP);                          // 0.1 m away
    EXPECT_EQ(limited.verdicts[1], sdk::MetricScorer::verdict_above_threshold);  // 0.7 m away
    EXPECT_NEAR(limited.costs[1], 0.7, 1e-12);
    const auto unlimited = harness::score(*scorer(), context(), candidates);
    EXPECT_EQ(unlimited.verdicts[1], GRASP_VERDICT_KEEP);
}

TEST(Euclidean, CandidatesInNamedFramesUseThoseFrames) {
    grasp_scoring_context c = context();
    const grasp_named_pose frames[] = {{"tray", "", {{1, 0, 0.5}, {0, 0, 0, 1}}}};
    c.frames = frames;
    c.frame_count = 1;
    const auto result =
        harness::score(*scorer(), c,
                       {make_candidate({0, 0, 0.25}, identity, "tray"), make_candidate({0, 0, 0.25}, identity, "world"),
                        make_candidate({0, 0, 0}, identity, "conveyor")});
    EXPECT_NEAR(result.costs[0], 0.25, 1e-12);
    EXPECT_NEAR(result.costs[1], std::hypot(1.0, 0.25), 1e-12);
    EXPECT_EQ(result.verdicts[2], sdk::verdict_unknown_frame);
}

TEST(Euclidean, NonFinitePosesAreDiscardedNotScored) {
    const auto result = harness::score(*scorer(), context(), {make_candidate({NAN, 0, 0})});
    EXPECT_EQ(result.verdicts[0], sdk::verdict_non_finite);
    EXPECT_TRUE(std::isfinite(result.costs[0]));
}

TEST(Euclidean, RefusesWeightsBelowOneAndNegativeThresholds) {
    EXPECT_THROW(scorer({{"weight", 0.5}}), plugins::PluginError);
    EXPECT_THROW(scorer({{"distance_threshold", -1}}), plugins::PluginError);
    EXPECT_THROW(scorer({{"weight", "heavy"}}), plugins::PluginError);
}

}  // namespace
