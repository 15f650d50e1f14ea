#include <grasp/physics/convex_parts.hpp>

#include <grasp/geometry/mesh_bvh.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace grasp::physics {

namespace {

// Inside when two of three rays (+x, +y, +z) cross the surface an odd number of times: one ray grazing an edge
// miscounts, three seldom do together.
bool inside(const geometry::MeshBvh& mesh, const Eigen::Vector3d& point) {
    int votes = 0;
    for (int axis = 0; axis < 3; ++axis) {
        int crossings = 0;
        double from = 0.0;
        while (const auto hit = mesh.first_hit(point, Eigen::Vector3d::Unit(axis), from)) {
            ++crossings;
            from = hit->distance + 1e-9;
        }
        votes += crossings % 2;
    }
    return votes >= 2;
}

// Lloyd's k-means from k-means++ seeds, with a fixed stream of choices.
std::vector<int> clusters(const std::vector<Eigen::Vector3d>& points, int k) {
    std::uint64_t state = 0x9E3779B97F4A7C15ULL;
    const auto uniform = [&state] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    std::vector<Eigen::Vector3d> centres{points.front()};
    std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
    while (static_cast<int>(centres.size()) < k && centres.size() < points.size()) {
        double total = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            nearest[i] = std::min(nearest[i], (points[i] - centres.back()).squaredNorm());
            total += nearest[i];
        }
        double pick = uniform() * total;
        std::size_t chosen = 0;
        while (chosen + 1 < points.size() && (pick -= nearest[chosen]) > 0.0) ++chosen;
        centres.push_back(points[chosen]);
    }
    std::vector<int> assignment(points.size(), -1);
    for (int iteration = 0; iteration < 50; ++iteration) {
        bool changed = false;
        for (std::size_t i = 0; i < points.size(); ++i) {
            int best = 0;
            for (std::size_t c = 1; c < centres.size(); ++c) {
                if ((points[i] - centres[c]).squaredNorm() <
                    (points[i] - centres[static_cast<std::size_t>(best)]).squaredNorm()) {
                    best = static_cast<int>(c);
                }
            }
            changed |= assignment[i] != best;
            assignment[i] = best;
        }
        if (!changed) break;
        std::vector<Eigen::Vector3d> sums(centres.size(), Eigen::Vector3d::Zero());
        std::vector<int> counts(centres.size(), 0);
        for (std::size_t i = 0; i < points.size(); ++i) {
            sums[static_cast<std::size_t>(assignment[i])] += points[i];
            ++counts[static_cast<std::size_t>(assignment[i])];
        }
        for (std::size_t c = 0; c < centres.size(); ++c) {
            if (counts[c] > 0) centres[c] = sums[c] / counts[c];
        }
    }
    return assignment;
}

}  // namespace

std::vector<ConvexPart> convex_parts(const std::vector<float>& vertices, const std::vector<uint32_t>& triangles,
                                     const Decomposition& decomposition) {
    if (decomposition.parts < 1) throw std::invalid_argument("a convex decomposition needs at least one part");
    if (decomposition.voxels_along_longest_side < 4) {
        throw std::invalid_argument("a convex decomposition needs at least four voxels along the longest side");
    }
    if (vertices.size() < 9 || triangles.size() < 3) throw std::invalid_argument("the mesh has no area");
    if (decomposition.parts == 1) {
        ConvexPart hull;
        for (std::size_t i = 0; i + 2 < vertices.size(); i += 3) {
            hull.vertices.emplace_back(vertices[i], vertices[i + 1], vertices[i + 2]);
        }
        return {hull};
    }
    const geometry::MeshBvh mesh(vertices, triangles);
    const Eigen::AlignedBox3d bounds = mesh.bounds();
    const double size = bounds.sizes().maxCoeff() / decomposition.voxels_along_longest_side;
    if (!(size > 0.0)) throw std::invalid_argument("the mesh has no extent");
    const Eigen::Vector3i cells = (bounds.sizes() / size).array().ceil().cast<int>().max(1);
    // A slight offset keeps voxel centres off the faces of meshes whose sides fall on the grid.
    const Eigen::Vector3d origin = bounds.min() + Eigen::Vector3d::Constant(size * 0.5 + size * 1.234e-4);
    std::vector<Eigen::Vector3d> solid;
    for (int x = 0; x < cells.x(); ++x)
        for (int y = 0; y < cells.y(); ++y)
            for (int z = 0; z < cells.z(); ++z) {
                const Eigen::Vector3d centre = origin + size * Eigen::Vector3d(x, y, z);
                if (inside(mesh, centre)) solid.push_back(centre);
            }
    if (solid.empty()) throw std::invalid_argument("the mesh encloses no voxel: it is open, flat or too thin");
    const std::vector<int> assignment = clusters(solid, decomposition.parts);
    std::vector<ConvexPart> parts(static_cast<std::size_t>(decomposition.parts));
    // A voxel's corners outside the mesh are taken in to its centre: the parts then stand inside the surface, where
    // whole voxels would stand up to half a voxel proud of it all round.
    for (std::size_t i = 0; i < solid.size(); ++i) {
        ConvexPart& part = parts[static_cast<std::size_t>(assignment[i])];
        part.vertices.push_back(solid[i]);
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
            const Eigen::Vector3d point = solid[i] + sign * (size / 2.0);
            if (inside(mesh, point)) part.vertices.push_back(point);
        }
    }
    // A cluster of one column of voxels is still a box; an empty one (fewer voxels than parts) is dropped.
    parts.erase(std::remove_if(parts.begin(), parts.end(), [](const ConvexPart& p) { return p.vertices.empty(); }),
                parts.end());
    return parts;
}

}  // namespace grasp::physics
