#include "plugin_harness.hpp"

#include <grasp/geometry/pose.hpp>
#include <grasp/sdk/scoring.hpp>

#include <gtest/gtest.h>

using namespace grasp;
using harness::make_candidate;

namespace {

const nlohmann::json thesis{{"ws_base_frame", "picking_box_center"},
                            {"min_azimuth_threshold", -180},
                            {"max_azimuth_threshold", 180},
                            {"min_polar_threshold", -70},
                            {"max_polar_threshold", 70},
                            {"min_radius_threshold", 0},
                            {"max_radius_threshold", 0.55},
                            {"plot_ws", false},
                            {"approach_offset", 0.1}};

// The box centre at (0.5, 0, 0); candidates given in the world, pointing down (TCP z = world -z) unless said.
const grasp_named_pose box_frame[] = {{"picking_box_center", "", {{0.5, 0, 0}, {0, 0, 0, 1}}}};
grasp_scoring_context context() {
    grasp_scoring_context c = harness::make_context({}, {});
    c.frames = box_frame;
    c.frame_count = 1;
    return c;
}
const Eigen::Quaterniond down(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));

TEST(Workspace, InsideTheSphereAndConeIsKeptWithNoCost) {
    const auto result = harness::score(*harness::make_instance(GRASP_PLUGIN_FILE, thesis), context(),
                                       {make_candidate({0.6, 0.1, 0.2}, down, "world")});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_EQ(result.verdicts[0], GRASP_VERDICT_KEEP);
    EXPECT_EQ(result.costs[0], 0.0);
}

TEST(Workspace, RadiusPolarAndAzimuthLimitsDiscard) {
    nlohmann::json config = thesis;
    config["min_azimuth_threshold"] = 0;
    config["max_azimuth_threshold"] = 90;
    config["approach_offset"] = 0;
    const auto result = harness::score(*harness::make_instance(GRASP_PLUGIN_FILE, config), context(),
                                       {make_candidate({0.5, 0, 0.6}, down, "world"),    // radius 0.6
                                        make_candidate({0.8, 0.0, 0.1}, down, "world"),  // polar 71.6°
                                        make_candidate({0.4, 0.1, 0.2}, down, "world"),  // azimuth 135°
                                        make_candidate({0.6, 0.1, 0.2}, down, "world")});
    EXPECT_EQ(result.verdicts[0], 16);
    EXPECT_EQ(result.verdicts[1], 18);
    EXPECT_EQ(result.verdicts[2], 17);
    EXPECT_EQ(result.verdicts[3], GRASP_VERDICT_KEEP);
}

TEST(Workspace, TheApproachPositionMustBeInsideToo) {
    // At radius 0.5 pointing down: the approach 0.1 m back is at radius 0.6, outside 0.55.
    const auto result = harness::score(*harness::make_instance(GRASP_PLUGIN_FILE, thesis), context(),
                                       {make_candidate({0.5, 0, 0.5}, down, "world")});
    EXPECT_EQ(result.verdicts[0], 19);
}

TEST(Workspace, AMissingFrameIsARequestErrorAndBadLimitsAreRefused) {
    const auto missing = harness::score(*harness::make_instance(GRASP_PLUGIN_FILE, thesis),
                                        harness::make_context({}, {}), {make_candidate({0, 0, 0})});
    EXPECT_EQ(missing.status, GRASP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(missing.message.find("picking_box_center"), std::string::npos);
    nlohmann::json bad = thesis;
    bad["min_polar_threshold"] = 80;
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, bad), plugins::PluginError);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"max_radius_threshold", 1}}), plugins::PluginError)
        << "ws_base_frame is required";
}

}  // namespace
