// The scene cloud indexed once per request: points bucketed into cells (sorted by cell, structure of arrays), so
// counting the points inside an oriented box visits only the cells its bounding box touches instead of the whole
// cloud (what a crop filter per candidate would do). With a voxel leaf the cells are the voxels and each holds the
// centroid of its points, which is what PCL's VoxelGrid computes, in the same pass.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace collision {

struct OrientedBox {
    Eigen::Isometry3d pose;  // the box centre and axes, in the scene's frame
    Eigen::Vector3d half_extent;
};

// Points read in place: `count` xyz float triples `stride` bytes apart, moved by `transform` into the index's frame.
struct PointSource {
    const float* xyz;
    std::size_t count;
    std::size_t stride;
    Eigen::Isometry3f transform;
};

class SceneIndex {
public:
    // Non-finite points are skipped. Cells are `cell_size` cubes, or the voxels of `voxel_leaf` (each reduced to
    // its points' centroid) when one is given.
    SceneIndex(const PointSource& source, double cell_size, std::optional<Eigen::Vector3d> voxel_leaf = std::nullopt);
    // `points` are xyz triples, already in the index's frame.
    SceneIndex(const std::vector<float>& points, double cell_size,
               std::optional<Eigen::Vector3d> voxel_leaf = std::nullopt);

    std::size_t size() const { return x_.size(); }

    // The number of points inside any of `boxes` (each point counted once), stopping early once it exceeds `limit`.
    // Safe to call from several threads at once.
    std::size_t count_inside(const std::vector<OrientedBox>& boxes, std::size_t limit) const;

private:
    struct Cell {
        int64_t x, y, z;
    };
    Cell cell_of(const Eigen::Vector3d& p) const;
    // [begin, end) of a cell's points; empty when it has none.
    std::pair<uint32_t, uint32_t> points_of(const Cell& c) const;

    Eigen::Vector3d cell_size_, inverse_size_;
    Cell low_{0, 0, 0}, high_{0, 0, 0};  // the occupied cells' box
    // Cells in a dense array over that box when it is small enough for the cloud, in a hash map otherwise.
    std::vector<uint32_t> dense_starts_;  // per cell (x fastest), plus one: where its points start
    std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> sparse_;
    std::vector<float> x_, y_, z_;  // sorted by cell
};

}  // namespace collision
