// Ray casting and box overlap through the mesh BVH: exact answers on a unit cube (outside, inside, past a first hit, a
// miss; a box across a face, an edge, beside it, inside it), and agreement with a brute-force test of every triangle
// on a real part's mesh.
#include "plugin_harness.hpp"
#include "reference_geometry.hpp"

#include <grasp/geometry/mesh_bvh.hpp>
#include <grasp/scene/scene_files.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using grasp::geometry::MeshBvh;

namespace {

MeshBvh unit_cube() {
    std::vector<float> v;
    for (int i = 0; i < 8; ++i) v.insert(v.end(), {i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f});
    // Counter-clockwise seen from outside.
    std::vector<uint32_t> t{0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                            2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return MeshBvh(std::move(v), std::move(t));
}

}  // namespace

TEST(MeshBvh, HitsAUnitCubeWhereItMust) {
    const MeshBvh cube = unit_cube();
    const auto below = cube.first_hit({0.1, 0.2, -5}, {0, 0, 2});
    ASSERT_TRUE(below);
    EXPECT_NEAR(below->distance, 4.5, 1e-12);
    EXPECT_TRUE(below->normal.isApprox(Eigen::Vector3d(0, 0, -1), 1e-12)) << below->normal.transpose();
    const auto inside = cube.first_hit({0, 0, 0}, {1, 0, 0});
    ASSERT_TRUE(inside);
    EXPECT_NEAR(inside->distance, 0.5, 1e-12);
    EXPECT_TRUE(inside->normal.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
    const auto far_side = cube.first_hit({-5, 0.1, 0.1}, {1, 0, 0}, 4.6);
    ASSERT_TRUE(far_side);
    EXPECT_NEAR(far_side->distance, 5.5, 1e-12);
    EXPECT_FALSE(cube.first_hit({2, 2, -5}, {0, 0, 1}));
    EXPECT_FALSE(cube.first_hit({0, 0, -5}, {0, 0, 1}, 0.0, 4.0)) << "beyond max_distance";
    EXPECT_FALSE(cube.first_hit({0, 0, -5}, {0, 0, -1})) << "behind the origin";
}

TEST(MeshBvh, AgreesWithTestingEveryTriangleOnARealPart) {
    const grasp::scene::Mesh mesh = grasp::scene::read_mesh(
        grasp::harness::source_dir() / "configs/scenes/support_bracket_table/support_bracket.stl", 0.1);
    const MeshBvh bvh(mesh.vertices, mesh.triangles);
    ASSERT_EQ(bvh.triangle_count(), mesh.triangles.size() / 3);
    const Eigen::AlignedBox3d box = bvh.bounds();
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss;
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d origin =
            box.center() + 0.15 * Eigen::Vector3d(gauss(random), gauss(random), gauss(random));
        const Eigen::Vector3d target =
            box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(unit(random), unit(random), unit(random)));
        const Eigen::Vector3d direction = (target - origin).normalized();
        const auto fast = bvh.first_hit(origin, direction);
        const auto slow = grasp::reference::nearest_hit(mesh.vertices, mesh.triangles, origin, direction);
        ASSERT_EQ(fast.has_value(), slow.has_value()) << "ray " << i;
        if (fast) {
            EXPECT_NEAR(fast->distance, *slow, 1e-9) << "ray " << i;
            ++hits;
        }
    }
    EXPECT_GT(hits, 1000);
}

TEST(MeshBvh, ABoxMeetsAUnitCubeWhereItsSurfaceIs) {
    const MeshBvh cube = unit_cube();
    using grasp::geometry::OrientedBox;
    const auto box = [](Eigen::Vector3d centre, Eigen::Vector3d half, double turn_about_z = 0.0) {
        return OrientedBox{centre, Eigen::AngleAxisd(turn_about_z, Eigen::Vector3d::UnitZ()).toRotationMatrix(), half};
    };
    EXPECT_TRUE(cube.overlaps(box({0, 0, 0.55}, {0.1, 0.1, 0.1}))) << "across the top face";
    EXPECT_FALSE(cube.overlaps(box({0, 0, 0.61}, {0.1, 0.1, 0.1}))) << "1 cm above it";
    EXPECT_FALSE(cube.overlaps(box({0, 0, 0}, {0.2, 0.2, 0.2}))) << "inside: only the surface counts";
    EXPECT_TRUE(cube.overlaps(box({0, 0, 0}, {2, 2, 2}))) << "around the whole cube";
    EXPECT_TRUE(cube.overlaps(box({0, 0, 0.5}, {0.1, 0.1, 0}))) << "flat on the face: touching counts";
    // A thin slab turned 45° across the cube's vertical edge at (0.5, 0.5): no corner of either lies inside the other,
    // only the edge passes through the slab; 1 mm further out it does not.
    const double s = std::sqrt(0.5);
    EXPECT_TRUE(cube.overlaps(box({0.5 + 0.03 * s, 0.5 + 0.03 * s, 0}, {0.04, 0.5, 0.1}, M_PI / 4)));
    EXPECT_FALSE(cube.overlaps(box({0.5 + 0.041 * s, 0.5 + 0.041 * s, 0}, {0.04, 0.5, 0.1}, M_PI / 4)));
}

TEST(MeshBvh, BoxOverlapAgreesWithTestingEveryTriangleOnARealPart) {
    const grasp::scene::Mesh mesh = grasp::scene::read_mesh(
        grasp::harness::source_dir() / "configs/scenes/support_bracket_table/support_bracket.stl", 0.1);
    const MeshBvh bvh(mesh.vertices, mesh.triangles);
    const Eigen::AlignedBox3d bounds = bvh.bounds();
    std::mt19937 random(12);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int meets = 0, misses = 0;
    for (int i = 0; i < 2000; ++i) {
        grasp::geometry::OrientedBox box;
        box.centre = bounds.min() - 0.01 * Eigen::Vector3d::Ones() +
                     (bounds.sizes() + 0.02 * Eigen::Vector3d::Ones())
                         .cwiseProduct(Eigen::Vector3d(unit(random), unit(random), unit(random)));
        box.axes = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
        box.half_extents =
            Eigen::Vector3d(0.001 + 0.02 * unit(random), 0.001 + 0.02 * unit(random), 0.03 * unit(random));
        const bool fast = bvh.overlaps(box);
        ASSERT_EQ(fast, grasp::reference::any_triangle_meets_box(mesh.vertices, mesh.triangles, box.centre, box.axes,
                                                                 box.half_extents))
            << "box " << i;
        (fast ? meets : misses)++;
    }
    EXPECT_GT(meets, 300);
    EXPECT_GT(misses, 300);
}
