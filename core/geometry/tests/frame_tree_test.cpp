#include <grasp/geometry/frame_tree.hpp>

#include <gtest/gtest.h>

#include <numbers>

using namespace grasp::geometry;

namespace {

Pose translation(double x, double y, double z) { return {{x, y, z}, Eigen::Quaterniond::Identity()}; }

TEST(FrameTree, ResolvesAnyFrameInAnyOther) {
    FrameTree tree;
    tree.set("robot_base", "world", translation(1, 0, 0));
    tree.set("tcp", "robot_base", {{0, 0, 0.5}, from_zyx({0, 0, std::numbers::pi / 2})});
    tree.set("object", "world", translation(0, 2, 0));
    const Pose tcp_in_world = tree.pose_of("tcp");
    EXPECT_TRUE(tcp_in_world.position.isApprox(Eigen::Vector3d(1, 0, 0.5)));
    // The object seen from the TCP: world offset (-1, 2, -0.5), then undo the TCP's 90° yaw.
    const Pose object_in_tcp = tree.pose_of("object", "tcp");
    EXPECT_TRUE(object_in_tcp.position.isApprox(Eigen::Vector3d(2, 1, -0.5), 1e-12));
    EXPECT_TRUE((tree.pose_of("tcp", "object") * object_in_tcp).isometry().isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_TRUE(tree.pose_of("world", "world").position.isZero());
}

TEST(FrameTree, UnknownFramesAreNamed) {
    FrameTree tree;
    tree.set("camera", "world", translation(0, 0, 1));
    try {
        tree.pose_of("camera", "picking_box_center");
        FAIL() << "expected a FrameError";
    } catch (const FrameError& e) {
        EXPECT_NE(std::string(e.what()).find("picking_box_center"), std::string::npos);
    }
    EXPECT_THROW(tree.set("tool", "tracker", Pose{}), FrameError);
}

TEST(FrameTree, RefusesCyclesAndAParentForTheWorld) {
    FrameTree tree;
    tree.set("a", "world", translation(1, 0, 0));
    tree.set("b", "a", translation(1, 0, 0));
    tree.set("c", "b", translation(1, 0, 0));
    EXPECT_THROW(tree.set("a", "c", Pose{}), FrameError);
    EXPECT_THROW(tree.set("a", "a", Pose{}), FrameError);
    EXPECT_THROW(tree.set("world", "a", Pose{}), FrameError);
    EXPECT_TRUE(tree.pose_of("c").position.isApprox(Eigen::Vector3d(3, 0, 0)));
}

TEST(FrameTree, ReparentingMovesTheSubtree) {
    FrameTree tree;
    tree.set("a", "world", translation(1, 0, 0));
    tree.set("b", "world", translation(0, 5, 0));
    tree.set("c", "a", translation(0, 0, 1));
    tree.set("a", "b", translation(1, 0, 0));
    EXPECT_TRUE(tree.pose_of("c").position.isApprox(Eigen::Vector3d(1, 5, 1)));
}

}  // namespace
