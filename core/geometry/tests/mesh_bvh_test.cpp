// Ray casting through the mesh BVH: exact answers on a unit cube (outside, inside, past a first hit, a miss), and
// agreement with a brute-force test of every triangle on a real part's mesh.
#include "plugin_harness.hpp"
#include "reference_geometry.hpp"

#include <grasp/geometry/mesh_bvh.hpp>
#include <grasp/scene/scene_files.hpp>

#include <gtest/gtest.h>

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
