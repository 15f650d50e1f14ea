#include "plugin_harness.hpp"

#include <grasp/sdk/scoring.hpp>

#include <gtest/gtest.h>

using namespace grasp;
using harness::make_candidate;

namespace {

// TCP at (0, 0, 1) looking straight down (turned 180° about x: its z is the world's -z); object at the origin.
grasp_scoring_context looking_down() {
    return harness::make_context({},
                                 {{0, 0, 1}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))});
}

TEST(Depth, CostIsTheDepthAlongTheTcpZOverTheWeight) {
    const auto depth = harness::make_instance(GRASP_PLUGIN_FILE, {{"weight", 4}});
    // (0.3, 0.2, 0.2) in the world is 0.8 m below the TCP: depth 0.8 whatever the sideways offset.
    const auto result =
        harness::score(*depth, looking_down(), {make_candidate({0.3, 0.2, 0.2}), make_candidate({0, 0, 1.5})});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_NEAR(result.costs[0], 0.8 / 4, 1e-12);
    EXPECT_NEAR(result.costs[1], 0.5 / 4, 1e-12) << "behind the TCP counts by its absolute depth";
}

TEST(Depth, TheThresholdDiscardsAndZeroTurnsItOff) {
    const std::vector<dataset::Candidate> candidates{make_candidate({0, 0, 0.5}), make_candidate({0, 0, -0.5})};
    const auto limited = harness::score(*harness::make_instance(GRASP_PLUGIN_FILE, {{"distance_threshold", 1}}),
                                        looking_down(), candidates);
    EXPECT_EQ(limited.verdicts[0], GRASP_VERDICT_KEEP);
    EXPECT_EQ(limited.verdicts[1], sdk::MetricScorer::verdict_above_threshold);
    EXPECT_EQ(harness::score(*harness::make_instance(GRASP_PLUGIN_FILE), looking_down(), candidates).verdicts[1],
              GRASP_VERDICT_KEEP);
}

TEST(Depth, AWeightBelowOneIsRefused) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"weight", 0.5}}), plugins::PluginError);
}

}  // namespace
