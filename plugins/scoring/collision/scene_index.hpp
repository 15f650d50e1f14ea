// The scene cloud indexed once per request: points bucketed into cubic cells (sorted by cell, structure of
// arrays), so counting the points inside an oriented box visits only the cells its bounding box touches instead of
// the whole cloud (what a crop filter per candidate would do).
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace grasp::collision {

struct OrientedBox {
    Eigen::Isometry3d pose;  // the box centre and axes, in the scene's frame
    Eigen::Vector3d half_extent;
};

class SceneIndex {
public:
    // `points` are xyz triples in the scene frame; non-finite points are skipped.
    SceneIndex(const std::vector<float>& points, double cell_size);

    std::size_t size() const { return x_.size(); }

    // The number of points inside any of `boxes` (each point counted once), stopping early once it exceeds `limit`.
    // Safe to call from several threads at once.
    std::size_t count_inside(const std::vector<OrientedBox>& boxes, std::size_t limit) const;

private:
    static uint64_t key(int64_t x, int64_t y, int64_t z);
    int64_t cell_of(double coordinate) const;

    double cell_size_;
    std::vector<float> x_, y_, z_;  // sorted by cell
    std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> cells_;  // cell -> [begin, end)
};

}  // namespace grasp::collision
