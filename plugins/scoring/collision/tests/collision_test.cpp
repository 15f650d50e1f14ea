#include "plugin_harness.hpp"
#include "scene_index.hpp"

#include <gtest/gtest.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <fstream>
#include <random>

using namespace grasp;
using collision::OrientedBox;
using collision::SceneIndex;

namespace {

std::size_t brute_force(const std::vector<float>& points, const std::vector<OrientedBox>& boxes) {
    std::size_t count = 0;
    for (std::size_t i = 0; i + 2 < points.size(); i += 3) {
        const Eigen::Vector3d p(points[i], points[i + 1], points[i + 2]);
        for (const OrientedBox& box : boxes) {
            const Eigen::Vector3d local = box.pose.inverse() * p;
            if ((local.cwiseAbs() - box.half_extent).maxCoeff() <= 0.0) {
                ++count;
                break;
            }
        }
    }
    return count;
}

TEST(SceneIndex, CountsLikeBruteForceAndStopsPastTheLimit) {
    std::mt19937 random(5);
    std::uniform_real_distribution<float> coordinate(-0.2f, 0.2f);
    std::vector<float> points;
    for (int i = 0; i < 30000; ++i)
        points.insert(points.end(), {coordinate(random), coordinate(random), coordinate(random)});
    const SceneIndex index(points, 0.01);
    EXPECT_EQ(index.size(), 30000u);
    for (int trial = 0; trial < 100; ++trial) {
        std::vector<OrientedBox> boxes;
        for (int b = 0; b < 1 + trial % 3; ++b) {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
            pose.translation() = Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random)) * 0.5;
            boxes.push_back({pose, Eigen::Vector3d(0.01 + 0.03 * (trial % 4), 0.02, 0.015)});
        }
        boxes.push_back(boxes.front());  // overlapping boxes: points count once
        const std::size_t expected = brute_force(points, boxes);
        EXPECT_EQ(index.count_inside(boxes, points.size()), expected) << "trial " << trial;
        if (expected > 3) {
            EXPECT_EQ(index.count_inside(boxes, 2), 3u) << "one past the limit, then stop";
        }
    }
}

TEST(SceneIndex, AFarOutlierMovesItToTheSparseLayoutWithTheSameCounts) {
    std::mt19937 random(8);
    std::uniform_real_distribution<float> coordinate(-0.2f, 0.2f);
    std::vector<float> points;
    for (int i = 0; i < 5000; ++i)
        points.insert(points.end(), {coordinate(random), coordinate(random), coordinate(random)});
    std::vector<float> with_outlier = points;
    with_outlier.insert(with_outlier.end(), {5000.f, 0.f, 0.f});
    const SceneIndex dense(points, 0.01), sparse(with_outlier, 0.01);
    for (int trial = 0; trial < 50; ++trial) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
        pose.translation() = Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
        const std::vector<OrientedBox> boxes{{pose, Eigen::Vector3d(0.04, 0.03, 0.05)}};
        EXPECT_EQ(dense.count_inside(boxes, 100000), brute_force(points, boxes));
        EXPECT_EQ(sparse.count_inside(boxes, 100000), brute_force(points, boxes));
    }
}

TEST(SceneIndex, ItsVoxelFilterKeepsWhatPclsVoxelGridKeeps) {
    std::mt19937 random(4);
    std::uniform_real_distribution<float> coordinate(-0.1f, 0.1f);
    std::vector<float> points;
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (int i = 0; i < 40000; ++i) {
        const pcl::PointXYZ p(coordinate(random), coordinate(random), 0.3f * coordinate(random));
        cloud->push_back(p);
        points.insert(points.end(), {p.x, p.y, p.z});
    }
    const Eigen::Vector3d leaf(0.005, 0.004, 0.006);
    const SceneIndex index(points, 0.01, leaf);
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(0.005f, 0.004f, 0.006f);
    pcl::PointCloud<pcl::PointXYZ> reference;
    grid.filter(reference);
    EXPECT_EQ(index.size(), reference.size());
    std::vector<float> centroids;
    for (const auto& p : reference) centroids.insert(centroids.end(), {p.x, p.y, p.z});
    for (int trial = 0; trial < 50; ++trial) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
        pose.translation() = Eigen::Vector3d(coordinate(random), coordinate(random), 0.3 * coordinate(random));
        const std::vector<OrientedBox> boxes{{pose, Eigen::Vector3d(0.03, 0.02, 0.025)}};
        const auto ours = static_cast<double>(index.count_inside(boxes, 1000000));
        // Centroids on a box face may fall either side after float rounding.
        EXPECT_NEAR(ours, static_cast<double>(brute_force(centroids, boxes)), 2.0) << "trial " << trial;
    }
}

const nlohmann::json thesis_collisions{{"gripper_tcp_frame", "gripper"},
                                       {"show_shapes", false},
                                       {"shapes",
                                        {{"0_box",
                                          {{"position", {{"x", 0}, {"y", 0.0055}, {"z", 0.011}}},
                                           {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}},
                                           {"dimension", {{"x", 0.020}, {"y", 0.011}, {"z", 0.022}}}}},
                                         {"1_box",
                                          {{"position", {{"x", 0}, {"y", -0.0055}, {"z", 0.011}}},
                                           {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}},
                                           {"dimension", {{"x", 0.020}, {"y", 0.011}, {"z", 0.022}}}}}}}};

// A two-finger candidate at the world origin: pre-grasp width 4 cm, grasp width 2 cm. Each finger's box then
// sweeps y in [0.010, 0.031] (and mirrored): closed it spans [0, 0.011], and it opens by 1 to 2 cm.
dataset::Candidate two_finger() {
    dataset::Candidate c = harness::make_candidate({0, 0, 0});
    c.gripper_type = 1;
    c.gripper_parameters = {100, 0.05, 0.04, 0.02, 0.04, 3};
    return c;
}

struct Cloud {
    std::vector<float> xyz;
    grasp_point_cloud_view view() const { return {xyz.data(), xyz.size() / 3, 3 * sizeof(float), nullptr, 0, ""}; }
};

TEST(CollisionPlugin, CountsPointsInTheFingerSweepAndNotBetweenTheFingers) {
    const Cloud cloud{{0.f, 0.015f, 0.011f,   // in the right finger's sweep
                       0.f, -0.025f, 0.02f,   // in the left finger's sweep
                       0.f, 0.005f, 0.011f,   // between the fingers: the object's place
                       0.f, 0.035f, 0.011f,   // beyond the pre-grasp opening
                       0.f, 0.015f, 0.03f}};  // past the finger tips
    const grasp_point_cloud_view view = cloud.view();
    grasp_scoring_context context = harness::make_context({}, {});
    context.scene_cloud = &view;
    const auto strict =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"collisions", thesis_collisions}, {"collision_threshold", 1}});
    auto result = harness::score(*strict, context, {two_finger()});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_EQ(result.verdicts[0], 16) << "2 points > 1";
    const auto lenient =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"collisions", thesis_collisions}, {"collision_threshold", 2}});
    result = harness::score(*lenient, context, {two_finger()});
    EXPECT_EQ(result.verdicts[0], GRASP_VERDICT_KEEP);
    // Without widths (another gripper type) the boxes are not swept: only the closed fingers count, and no point is
    // there.
    dataset::Candidate suction = two_finger();
    suction.gripper_type = 3;
    result = harness::score(*strict, context, {suction});
    EXPECT_EQ(result.verdicts[0], GRASP_VERDICT_KEEP);
}

TEST(CollisionPlugin, ReadsAPcdFileInItsFrameAndNeedsSomeCloud) {
    harness::TemporaryFolder folder;
    // One point 1 m up in a "camera" frame that sits 1 m below the world origin: (0, 0.015, 0.011) in the world.
    std::ofstream(folder.path() / "scene.pcd")
        << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
           "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n0 0.015 1.011\n";
    const auto plugin =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"collisions", thesis_collisions},
                                                   {"cloud_file", (folder.path() / "scene.pcd").string()},
                                                   {"cloud_frame", "camera"}});
    grasp_scoring_context context = harness::make_context({}, {});
    const grasp_named_pose camera[] = {{"camera", "", {{0, 0, -1}, {0, 0, 0, 1}}}};
    context.frames = camera;
    context.frame_count = 1;
    const auto result = harness::score(*plugin, context, {two_finger()});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_EQ(result.verdicts[0], 16);

    const auto cloudless = harness::make_instance(GRASP_PLUGIN_FILE, {{"collisions", thesis_collisions}});
    const auto refused = harness::score(*cloudless, harness::make_context({}, {}), {two_finger()});
    EXPECT_EQ(refused.status, GRASP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(refused.message.find("needs a scene cloud"), std::string::npos);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE,
                                        {{"collisions", thesis_collisions}, {"cloud_topic", "/ambient_point_cloud"}}),
                 plugins::PluginError);
}

std::string refusal(const nlohmann::json& config) { return harness::creation_refusal(GRASP_PLUGIN_FILE, config); }

// Each configuration error names its key; a cloud file that is not one (PCL crashed on this one) is refused too.
TEST(CollisionPlugin, BadConfigurationsAreRefusedNamingTheKey) {
    harness::TemporaryFolder folder;
    const auto garbage = folder.path() / "garbage.pcd";
    std::ofstream(garbage) << "not a point cloud\n";
    const auto with = [&](nlohmann::json extra) {
        nlohmann::json config{{"collisions", thesis_collisions}};
        config.update(extra);
        return config;
    };
    const std::vector<std::pair<nlohmann::json, std::string>> cases{
        {with({{"cloud_file", garbage.string()}}), "cloud_file: " + garbage.string() + ": error: not a PCD file"},
        {with({{"cloud_file", (folder.path() / "scene.xyz").string()}}), "cloud_file: "},
        {with({{"voxel_grid_filter", {{"activate", true}, {"leaf_sizes", {0.01, 0, 0.01}}}}}),
         "voxel_grid_filter/leaf_sizes: three positive sizes"},
        {{{"collisions", {{"gripper_tcp_frame", "gripper"}, {"shapes", nlohmann::json::object()}}}},
         "collisions/shapes: at least one box"},
        {{{"collisions",
           {{"gripper_tcp_frame", "gripper"},
            {"shapes",
             {{"0_box",
               {{"position", {{"x", 0}, {"y", 0}, {"z", 0}}},
                {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 0}}},
                {"dimension", {{"x", 0.01}, {"y", 0.01}, {"z", 0.01}}}}}}}}}},
         "collisions/shapes/0_box/orientation: the quaternion is zero"},
    };
    for (const auto& [config, expected] : cases) {
        EXPECT_NE(refusal(config).find(expected), std::string::npos) << refusal(config) << "\nexpected " << expected;
    }
}

}  // namespace
