#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace grasp;

namespace {

grasp_pose_result get(const plugins::PluginInstance& instance, grasp_status expected = GRASP_OK) {
    const auto& interface = instance.interface<grasp_localisation_interface>(GRASP_LOCALISATION_INTERFACE_ID);
    EXPECT_EQ(interface.check_ready(instance.raw(), nullptr), GRASP_OK);
    const grasp_pose_request request{sizeof(grasp_pose_request), 0, 1.0, 3.0};
    grasp_pose_result result{};
    EXPECT_EQ(interface.get_pose(instance.raw(), &request, &result, nullptr), expected);
    return result;
}

TEST(StaticPose, AnswersTheConfiguredPoseNormalised) {
    const auto instance = harness::make_instance(
        GRASP_PLUGIN_FILE, {{"position", {0.5, -0.25, 0.1}}, {"orientation", {0, 0, 2, 2}}, {"quality", 0.75}});
    const grasp_pose_result result = get(*instance);
    EXPECT_EQ(result.pose.position[0], 0.5);
    EXPECT_EQ(result.pose.position[1], -0.25);
    EXPECT_NEAR(result.pose.orientation[2], std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(result.pose.orientation[3], std::sqrt(0.5), 1e-15);
    EXPECT_EQ(result.quality, 0.75);
    EXPECT_EQ(result.sample_count, 1u);
    EXPECT_EQ(result.struct_size, sizeof(grasp_pose_result));
}

TEST(StaticPose, DefaultsToTheWorldOrigin) {
    const grasp_pose_result result = get(*harness::make_instance(GRASP_PLUGIN_FILE));
    EXPECT_EQ(result.pose.position[2], 0.0);
    EXPECT_EQ(result.pose.orientation[3], 1.0);
}

TEST(StaticPose, RefusesBrokenPoses) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"orientation", {0, 0, 0, 0}}}), plugins::PluginError);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"position", {1, 2}}}), plugins::PluginError);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"quality", 2}}), plugins::PluginError);
}

}  // namespace
