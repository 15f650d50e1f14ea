#include "scene_index.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace collision {

namespace {

constexpr int64_t cell_limit = int64_t{1} << 20;  // cells further out are clamped: only speed suffers, not counts
constexpr std::size_t dense_cells_per_point = 2;

uint64_t sparse_key(int64_t x, int64_t y, int64_t z) {
    auto bits = [](int64_t v) { return static_cast<uint64_t>(v + cell_limit) & ((uint64_t{1} << 21) - 1); };
    return bits(x) | bits(y) << 21 | bits(z) << 42;
}

}  // namespace

// Multiplying by the inverse size, as PCL's VoxelGrid does, so both put a point in the same voxel.
SceneIndex::Cell SceneIndex::cell_of(const Eigen::Vector3d& p) const {
    auto axis = [&](int i) {
        return std::clamp(static_cast<int64_t>(std::floor(p(i) * inverse_size_(i))), -cell_limit + 1, cell_limit - 2);
    };
    return {axis(0), axis(1), axis(2)};
}

SceneIndex::SceneIndex(const std::vector<float>& points, double cell_size, std::optional<Eigen::Vector3d> voxel_leaf) :
    SceneIndex(PointSource{points.data(), points.size() / 3, 3 * sizeof(float), Eigen::Isometry3f::Identity()},
               cell_size, voxel_leaf) {}

SceneIndex::SceneIndex(const PointSource& source, double cell_size, std::optional<Eigen::Vector3d> voxel_leaf) :
    cell_size_(voxel_leaf ? *voxel_leaf : Eigen::Vector3d::Constant(cell_size)) {
    const bool moved = !source.transform.isApprox(Eigen::Isometry3f::Identity());
    auto point = [&](std::size_t index) -> Eigen::Vector3f {
        const auto* xyz =
            reinterpret_cast<const float*>(reinterpret_cast<const unsigned char*>(source.xyz) + index * source.stride);
        const Eigen::Vector3f p(xyz[0], xyz[1], xyz[2]);
        return moved ? Eigen::Vector3f(source.transform * p) : p;
    };
    if (!(cell_size_.minCoeff() > 0.0)) throw std::invalid_argument("cell and voxel sizes must be positive");
    inverse_size_ = cell_size_.cwiseInverse();
    // The box of the finite points (the cells follow: floor is monotonic), in one branch-light pass.
    std::vector<uint32_t> finite;
    finite.reserve(source.count);
    Eigen::Vector3f lowest = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), highest = -lowest;
    for (std::size_t i = 0; i < source.count; ++i) {
        const Eigen::Vector3f p = point(i);
        if (!p.allFinite()) continue;
        finite.push_back(static_cast<uint32_t>(i));
        lowest = lowest.cwiseMin(p);
        highest = highest.cwiseMax(p);
    }
    if (finite.empty()) return;
    low_ = cell_of(lowest.cast<double>());
    high_ = cell_of(highest.cast<double>());
    const double box_cells = static_cast<double>(high_.x - low_.x + 1) * static_cast<double>(high_.y - low_.y + 1) *
                             static_cast<double>(high_.z - low_.z + 1);
    const bool dense =
        box_cells <= static_cast<double>(std::max<std::size_t>(dense_cells_per_point * finite.size(), 1u << 20));
    const auto nx = static_cast<uint64_t>(high_.x - low_.x + 1), ny = static_cast<uint64_t>(high_.y - low_.y + 1);
    auto dense_key = [&](const Cell& c) {
        return (static_cast<uint64_t>(c.z - low_.z) * ny + static_cast<uint64_t>(c.y - low_.y)) * nx +
               static_cast<uint64_t>(c.x - low_.x);
    };
    auto point_cell = [&](uint32_t index) { return cell_of(point(index).cast<double>()); };

    if (dense && voxel_leaf) {
        // The common case, in two passes and no sort: sum the points per voxel, then keep each voxel's centroid.
        struct Sum {  // floats, as VoxelGrid: 16 bytes a voxel keeps the array in cache
            float x = 0, y = 0, z = 0;
            uint32_t n = 0;
        };
        std::vector<Sum> sums(static_cast<std::size_t>(box_cells));
        for (const uint32_t index : finite) {
            const Eigen::Vector3f p = point(index);
            Sum& sum = sums[dense_key(cell_of(p.cast<double>()))];
            sum.x += p.x();
            sum.y += p.y();
            sum.z += p.z();
            ++sum.n;
        }
        dense_starts_.assign(sums.size() + 1, 0);
        for (std::size_t c = 0; c < sums.size(); ++c) {
            dense_starts_[c + 1] = dense_starts_[c];
            if (sums[c].n == 0) continue;
            const auto n = static_cast<float>(sums[c].n);
            x_.push_back(sums[c].x / n);
            y_.push_back(sums[c].y / n);
            z_.push_back(sums[c].z / n);
            ++dense_starts_[c + 1];
        }
        return;
    }
    std::vector<Cell> cells(finite.size());
    for (std::size_t k = 0; k < finite.size(); ++k) cells[k] = point_cell(finite[k]);

    // The points in cell order: a counting sort over the dense box, or a sort by key.
    std::vector<uint32_t> order(finite.size());  // positions in `finite`
    std::vector<uint64_t> keys(finite.size());
    if (dense) {
        for (std::size_t k = 0; k < cells.size(); ++k) keys[k] = dense_key(cells[k]);
        dense_starts_.assign(static_cast<std::size_t>(box_cells) + 1, 0);
        for (const uint64_t key : keys) ++dense_starts_[key + 1];
        std::partial_sum(dense_starts_.begin(), dense_starts_.end(), dense_starts_.begin());
        std::vector<uint32_t> next(dense_starts_.begin(), dense_starts_.end() - 1);
        for (std::size_t k = 0; k < keys.size(); ++k) order[next[keys[k]]++] = static_cast<uint32_t>(k);
    } else {
        for (std::size_t k = 0; k < cells.size(); ++k) keys[k] = sparse_key(cells[k].x, cells[k].y, cells[k].z);
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
    }

    // Runs of one cell each: its points, or (voxel filter) their centroid.
    std::vector<uint32_t> run_sizes;
    for (std::size_t start = 0; start < order.size();) {
        std::size_t end = start + 1;
        while (end < order.size() && keys[order[end]] == keys[order[start]]) ++end;
        if (voxel_leaf) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (std::size_t k = start; k < end; ++k) sum += point(finite[order[k]]).cast<double>();
            const Eigen::Vector3d centroid = sum / static_cast<double>(end - start);
            x_.push_back(static_cast<float>(centroid.x()));
            y_.push_back(static_cast<float>(centroid.y()));
            z_.push_back(static_cast<float>(centroid.z()));
            run_sizes.push_back(1);
        } else {
            for (std::size_t k = start; k < end; ++k) {
                const Eigen::Vector3f p = point(finite[order[k]]);
                x_.push_back(p.x());
                y_.push_back(p.y());
                z_.push_back(p.z());
            }
            run_sizes.push_back(static_cast<uint32_t>(end - start));
        }
        if (!dense) {
            const uint32_t begin = static_cast<uint32_t>(x_.size()) - run_sizes.back();
            sparse_.emplace(keys[order[start]], std::make_pair(begin, static_cast<uint32_t>(x_.size())));
        }
        start = end;
    }
}

std::pair<uint32_t, uint32_t> SceneIndex::points_of(const Cell& c) const {
    const auto found = sparse_.find(sparse_key(c.x, c.y, c.z));
    return found == sparse_.end() ? std::make_pair(0u, 0u) : found->second;
}

std::size_t SceneIndex::count_inside(const std::vector<OrientedBox>& boxes, std::size_t limit) const {
    if (x_.empty()) return 0;
    struct Local {
        Eigen::Matrix3f rotation;  // scene -> box coordinates, as floats like the points
        Eigen::Vector3f offset, half;
    };
    std::vector<Local> local;
    std::vector<std::pair<uint32_t, uint32_t>> ranges;  // point ranges to test; merged, so a point counts once
    for (const OrientedBox& box : boxes) {
        const Eigen::Isometry3d to_box = box.pose.inverse();
        local.push_back(
            {to_box.linear().cast<float>(), to_box.translation().cast<float>(), box.half_extent.cast<float>()});
        const Eigen::Vector3d reach = box.pose.linear().cwiseAbs() * box.half_extent;
        Cell from = cell_of(box.pose.translation() - reach), to = cell_of(box.pose.translation() + reach);
        from = {std::max(from.x, low_.x), std::max(from.y, low_.y), std::max(from.z, low_.z)};
        to = {std::min(to.x, high_.x), std::min(to.y, high_.y), std::min(to.z, high_.z)};
        if (from.x > to.x || from.y > to.y || from.z > to.z) continue;
        for (int64_t z = from.z; z <= to.z; ++z) {
            for (int64_t y = from.y; y <= to.y; ++y) {
                if (!dense_starts_.empty()) {  // a row of cells is one contiguous range of points
                    const auto nx = static_cast<std::size_t>(high_.x - low_.x + 1),
                               ny = static_cast<std::size_t>(high_.y - low_.y + 1);
                    const std::size_t row =
                        (static_cast<std::size_t>(z - low_.z) * ny + static_cast<std::size_t>(y - low_.y)) * nx;
                    const uint32_t begin = dense_starts_[row + static_cast<std::size_t>(from.x - low_.x)];
                    const uint32_t end = dense_starts_[row + static_cast<std::size_t>(to.x - low_.x) + 1];
                    if (begin < end) ranges.emplace_back(begin, end);
                    continue;
                }
                for (int64_t x = from.x; x <= to.x; ++x) {
                    const auto run = points_of({x, y, z});
                    if (run.first < run.second) ranges.push_back(run);
                }
            }
        }
    }
    std::sort(ranges.begin(), ranges.end());
    std::size_t count = 0;
    uint32_t done = 0;  // points below this were tested
    for (const auto& [range_begin, end] : ranges) {
        for (uint32_t p = std::max(range_begin, done); p < end; ++p) {
            const Eigen::Vector3f point(x_[p], y_[p], z_[p]);
            for (const Local& box : local) {
                const Eigen::Vector3f inside = box.rotation * point + box.offset;
                if (std::abs(inside.x()) <= box.half.x() && std::abs(inside.y()) <= box.half.y() &&
                    std::abs(inside.z()) <= box.half.z()) {
                    if (++count > limit) return count;
                    break;
                }
            }
        }
        done = std::max(done, end);
    }
    return count;
}

}  // namespace collision
