#include "plugin_harness.hpp"

#include <grasp/geometry/pose.hpp>

#include <gtest/gtest.h>

using namespace grasp;
using geometry::degrees_to_radians;
using harness::make_candidate;

namespace {

Eigen::Quaterniond zyx(double roll, double pitch, double yaw) {
    return geometry::from_zyx({degrees_to_radians(roll), degrees_to_radians(pitch), degrees_to_radians(yaw)});
}

const nlohmann::json thesis{{"weight", 150}, {"min_angle_threshold", -35}, {"max_angle_threshold", 35}};

TEST(TcpAngles, EachMeasuresItsAngleOfTheRotationFromTheTcp) {
    // TCP yawed 90°; the candidate (object at the origin, unturned) has roll 10, pitch -20, yaw 120 in the world:
    // relative to the TCP that is roll 10, pitch -20, yaw 30 (the yaw is the first rotation, so they subtract).
    const grasp_scoring_context context = harness::make_context({}, {{0, 0, 0}, zyx(0, 0, 90)});
    const std::vector<dataset::Candidate> candidates{make_candidate({0, 0, 0}, zyx(10, -20, 120))};
    for (const auto& [name, expected] :
         std::vector<std::pair<std::string, double>>{{"roll", 10}, {"pitch", -20}, {"yaw", 30}}) {
        const auto result =
            harness::score(*harness::make_named_instance(GRASP_PLUGIN_FILE, name, thesis), context, candidates);
        ASSERT_EQ(result.status, GRASP_OK) << name << ": " << result.message;
        EXPECT_NEAR(result.costs[0], std::abs(expected) / 150.0, 1e-9) << name;
        EXPECT_EQ(result.verdicts[0], GRASP_VERDICT_KEEP) << name;
    }
}

TEST(TcpAngles, OutsideMinOrMaxIsDiscarded) {
    const grasp_scoring_context context = harness::make_context({}, {});
    const auto roll = harness::make_named_instance(GRASP_PLUGIN_FILE, "roll", thesis);
    const auto result =
        harness::score(*roll, context,
                       {make_candidate({0, 0, 0}, zyx(-40, 0, 0)), make_candidate({0, 0, 0}, zyx(35, 0, 0)),
                        make_candidate({0, 0, 0}, zyx(36, 0, 0))});
    EXPECT_EQ(result.verdicts[0], 16);
    EXPECT_EQ(result.verdicts[1], GRASP_VERDICT_KEEP) << "the limits are inclusive";
    EXPECT_EQ(result.verdicts[2], 17);
    const auto& interface = roll->interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID);
    EXPECT_STREQ(interface.describe_verdict(roll->raw(), 17), "angle above max_angle_threshold");
}

TEST(TcpAngles, MinAboveMaxIsRefused) {
    EXPECT_THROW(harness::make_named_instance(GRASP_PLUGIN_FILE, "yaw",
                                              {{"min_angle_threshold", 10}, {"max_angle_threshold", -10}}),
                 plugins::PluginError);
}

}  // namespace
