// Convex parts of a mesh: a convex mesh is matched by its parts; the bracket, which is not convex, is filled in by
// one hull and much less by its parts. The checks sample points and test them against the mesh (ray parity) and the
// parts (their hulls), apart from the code under test.
#include <grasp/physics/convex_parts.hpp>

#include <grasp/geometry/mesh_bvh.hpp>
#include <grasp/scene/scene_files.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace {

using grasp::physics::convex_parts;
using grasp::physics::ConvexPart;

// The points of `part` extreme along 300 spread directions: hull vertices, enough to stand for a blob's hull.
std::vector<Eigen::Vector3d> extremes(const ConvexPart& part) {
    std::vector<Eigen::Vector3d> kept;
    for (int i = 0; i < 300; ++i) {  // a Fibonacci sphere
        const double z = 1.0 - 2.0 * (i + 0.5) / 300.0, r = std::sqrt(1.0 - z * z), phi = i * 2.399963229728653;
        const Eigen::Vector3d direction(r * std::cos(phi), r * std::sin(phi), z);
        kept.push_back(*std::max_element(part.vertices.begin(), part.vertices.end(), [&](const auto& a, const auto& b) {
            return a.dot(direction) < b.dot(direction);
        }));
    }
    return kept;
}

// Whether p is in the hull of `points`: Frank–Wolfe towards p from a hull point x. With d = p - x, no hull point
// reaches past x + d along d when p is outside near x; p is proven outside once max (v - x)·d < d·d, since p itself,
// if inside, would reach d·d. Points within 0.1 mm of the hull, or not settled, count as inside.
bool in_hull(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points) {
    Eigen::Vector3d x = points.front();
    for (int iteration = 0; iteration < 300; ++iteration) {
        const Eigen::Vector3d d = p - x;
        if (d.norm() < 1e-4) return true;
        const Eigen::Vector3d* far = &points.front();
        for (const Eigen::Vector3d& v : points) {
            if (v.dot(d) > far->dot(d)) far = &v;
        }
        const Eigen::Vector3d step = *far - x;
        if (step.dot(d) < d.squaredNorm()) return false;
        x += std::clamp(d.dot(step) / step.squaredNorm(), 0.0, 1.0) * step;
    }
    return true;
}

bool in_mesh(const Eigen::Vector3d& p, const grasp::geometry::MeshBvh& mesh) {
    int crossings = 0;
    double from = 0.0;
    while (const auto hit = mesh.first_hit(p, Eigen::Vector3d(0.577, 0.578, 0.5762), from)) {
        ++crossings;
        from = hit->distance + 1e-9;
    }
    return crossings % 2 == 1;
}

struct Fill {
    double false_solid = 0.0;  // solid the parts have outside the mesh, as a share of the mesh's volume
    double missed = 0.0;       // the mesh's volume the parts do not have
};

Fill fill(const std::vector<float>& vertices, const std::vector<uint32_t>& triangles,
          const std::vector<ConvexPart>& parts) {
    const grasp::geometry::MeshBvh mesh(vertices, triangles);
    const Eigen::AlignedBox3d box = mesh.bounds();
    std::vector<std::vector<Eigen::Vector3d>> hulls;
    std::vector<Eigen::AlignedBox3d> boxes;
    for (const auto& part : parts) {
        hulls.push_back(extremes(part));
        Eigen::AlignedBox3d b;
        for (const auto& v : part.vertices) b.extend(v);
        boxes.push_back(b);
    }
    std::uint64_t state = 1;
    const auto uniform = [&state] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    int solid = 0, false_solid = 0, missed = 0;
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d p =
            box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(uniform(), uniform(), uniform()));
        bool in_parts = false;
        for (std::size_t k = 0; k < parts.size() && !in_parts; ++k) {
            in_parts = boxes[k].contains(p) && in_hull(p, hulls[k]);
        }
        const bool inside = in_mesh(p, mesh);
        solid += inside;
        false_solid += in_parts && !inside;
        missed += inside && !in_parts;
    }
    return {static_cast<double>(false_solid) / solid, static_cast<double>(missed) / solid};
}

grasp::physics::ObjectModel object_of(std::vector<ConvexPart> parts) {
    grasp::physics::ObjectModel object;
    object.parts = std::move(parts);
    return object;
}

TEST(ConvexParts, ACubesPartsAreTheCube) {
    // A 20 mm cube, twelve triangles wound outward.
    const std::vector<float> v{0, 0, 0,    .02f, 0, 0,    .02f, .02f, 0,    0, .02f, 0,
                               0, 0, .02f, .02f, 0, .02f, .02f, .02f, .02f, 0, .02f, .02f};
    const std::vector<uint32_t> t{0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                  2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3};
    const auto engine = grasp::physics::mujoco_engine();
    EXPECT_NEAR(engine->volume(object_of(convex_parts(v, t, {1, 40}))), 8e-6, 8e-8);
    const auto six = convex_parts(v, t, {6, 20});
    EXPECT_EQ(six.size(), 6u);
    const Fill cube = fill(v, t, six);
    EXPECT_LT(cube.false_solid, 0.01) << "a convex mesh has no concave corner to fill";
    EXPECT_LT(cube.missed, 0.1) << "the parts stand inside the surface by up to half a voxel";
    EXPECT_THROW(convex_parts(v, t, {0, 40}), std::invalid_argument);
    EXPECT_THROW(convex_parts(v, t, {6, 3}), std::invalid_argument);
    EXPECT_THROW(convex_parts({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, {6, 20}), std::invalid_argument) << "flat";
}

TEST(ConvexParts, TheBracketsPartsFillItsLFarLessThanItsHull) {
    const auto mesh = grasp::scene::read_mesh(
        grasp::harness::source_dir() / "configs/scenes/support_bracket_table/support_bracket.stl", 0.1);
    const Fill hull = fill(mesh.vertices, mesh.triangles, convex_parts(mesh.vertices, mesh.triangles, {1, 40}));
    const Fill parts = fill(mesh.vertices, mesh.triangles, convex_parts(mesh.vertices, mesh.triangles));
    std::printf("bracket: one hull %.1f %% false solid, %.1f %% missed; 32 parts %.1f %%, %.1f %%\n",
                100 * hull.false_solid, 100 * hull.missed, 100 * parts.false_solid, 100 * parts.missed);
    // Measured: 22.4 % for the hull; 7.8 % and 2.9 % for the parts (what is left is where a cluster spans a
    // concave corner: 48 parts leave 5.3 %, 8 parts 14 %).
    EXPECT_GT(hull.false_solid, 0.15) << "one hull fills the L";
    EXPECT_LT(parts.false_solid, hull.false_solid / 2.0);
    EXPECT_LT(parts.missed, 0.05) << "a part stands inside the surface by up to half a voxel";
}

}  // namespace
