#include "scene_index.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace grasp::collision {

namespace {

constexpr int64_t cell_range = int64_t{1} << 20;  // 21 bits per axis in a key: ±10 km at 1 cm cells

}  // namespace

uint64_t SceneIndex::key(int64_t x, int64_t y, int64_t z) {
    auto bits = [](int64_t v) { return static_cast<uint64_t>(v + cell_range) & ((uint64_t{1} << 21) - 1); };
    return bits(x) | bits(y) << 21 | bits(z) << 42;
}

int64_t SceneIndex::cell_of(double coordinate) const {
    return std::clamp(static_cast<int64_t>(std::floor(coordinate / cell_size_)), -cell_range + 1, cell_range - 2);
}

SceneIndex::SceneIndex(const std::vector<float>& points, double cell_size) : cell_size_(cell_size) {
    if (!(cell_size > 0.0)) throw std::invalid_argument("the index cell size must be positive");
    std::vector<std::pair<uint64_t, uint32_t>> order;
    order.reserve(points.size() / 3);
    for (std::size_t i = 0; i + 2 < points.size(); i += 3) {
        if (!std::isfinite(points[i]) || !std::isfinite(points[i + 1]) || !std::isfinite(points[i + 2])) continue;
        order.emplace_back(key(cell_of(points[i]), cell_of(points[i + 1]), cell_of(points[i + 2])), static_cast<uint32_t>(i / 3));
    }
    std::sort(order.begin(), order.end());
    x_.reserve(order.size());
    y_.reserve(order.size());
    z_.reserve(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t p = 3 * static_cast<std::size_t>(order[k].second);
        x_.push_back(points[p]);
        y_.push_back(points[p + 1]);
        z_.push_back(points[p + 2]);
        auto [slot, fresh] = cells_.try_emplace(order[k].first, static_cast<uint32_t>(k), static_cast<uint32_t>(k + 1));
        if (!fresh) slot->second.second = static_cast<uint32_t>(k + 1);
    }
}

std::size_t SceneIndex::count_inside(const std::vector<OrientedBox>& boxes, std::size_t limit) const {
    struct Local {
        Eigen::Matrix3f rotation;  // scene -> box coordinates, as floats like the points
        Eigen::Vector3f offset, half;
    };
    std::vector<Local> local;
    std::vector<uint64_t> cells;  // every cell any box's bounding box touches, each once: a point counts once
    for (const OrientedBox& box : boxes) {
        const Eigen::Isometry3d to_box = box.pose.inverse();
        local.push_back({to_box.linear().cast<float>(), to_box.translation().cast<float>(), box.half_extent.cast<float>()});
        const Eigen::Vector3d reach = box.pose.linear().cwiseAbs() * box.half_extent;
        const Eigen::Vector3d low = box.pose.translation() - reach, high = box.pose.translation() + reach;
        for (int64_t cz = cell_of(low.z()); cz <= cell_of(high.z()); ++cz) {
            for (int64_t cy = cell_of(low.y()); cy <= cell_of(high.y()); ++cy) {
                for (int64_t cx = cell_of(low.x()); cx <= cell_of(high.x()); ++cx) cells.push_back(key(cx, cy, cz));
            }
        }
    }
    if (boxes.size() > 1) {
        std::sort(cells.begin(), cells.end());
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    }
    std::size_t count = 0;
    for (const uint64_t cell : cells) {
        const auto found = cells_.find(cell);
        if (found == cells_.end()) continue;
        for (uint32_t p = found->second.first; p < found->second.second; ++p) {
            const Eigen::Vector3f point(x_[p], y_[p], z_[p]);
            for (const Local& box : local) {
                const Eigen::Vector3f inside = box.rotation * point + box.offset;
                if (std::abs(inside.x()) <= box.half.x() && std::abs(inside.y()) <= box.half.y() && std::abs(inside.z()) <= box.half.z()) {
                    if (++count > limit) return count;
                    break;
                }
            }
        }
    }
    return count;
}

}  // namespace grasp::collision
