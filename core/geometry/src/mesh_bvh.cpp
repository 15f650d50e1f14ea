#include "grasp/geometry/mesh_bvh.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace grasp::geometry {

namespace {

constexpr uint32_t leaf_size = 4;

// The slab test: where the ray enters and leaves the box, or false when it misses within [near, far].
bool crosses(const Eigen::AlignedBox3f& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& inverse, double near,
             double far) {
    for (int axis = 0; axis < 3; ++axis) {
        double t0 = (box.min()[axis] - origin[axis]) * inverse[axis];
        double t1 = (box.max()[axis] - origin[axis]) * inverse[axis];
        if (t0 > t1) std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
        if (near > far) return false;
    }
    return true;
}

}  // namespace

MeshBvh::MeshBvh(std::vector<float> vertices, std::vector<uint32_t> triangles) :
    vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
    if (vertices_.size() % 3 != 0 || triangles_.size() % 3 != 0) {
        throw std::invalid_argument("a mesh needs xyz vertex triplets and index triplets");
    }
    const auto vertex_count = static_cast<uint32_t>(vertices_.size() / 3);
    if (std::any_of(triangles_.begin(), triangles_.end(), [&](uint32_t i) { return i >= vertex_count; })) {
        throw std::invalid_argument("a triangle refers to a vertex the mesh does not have");
    }
    order_.resize(triangle_count());
    std::iota(order_.begin(), order_.end(), 0u);
    nodes_.reserve(2 * triangle_count() / leaf_size + 1);
    std::vector<Eigen::Vector3f> centres(triangle_count());
    for (uint32_t t = 0; t < centres.size(); ++t) {
        centres[t] = (vertex(triangles_[3 * t]) + vertex(triangles_[3 * t + 1]) + vertex(triangles_[3 * t + 2])) / 3.0f;
    }
    if (!order_.empty()) build(0, static_cast<uint32_t>(order_.size()), centres);
}

Eigen::Map<const Eigen::Vector3f> MeshBvh::vertex(uint32_t index) const {
    return Eigen::Map<const Eigen::Vector3f>(&vertices_[3 * index]);
}

uint32_t MeshBvh::build(uint32_t begin, uint32_t end, const std::vector<Eigen::Vector3f>& centres) {
    Eigen::AlignedBox3f box, spread;
    for (uint32_t i = begin; i < end; ++i) {
        const uint32_t t = order_[i];
        for (int k = 0; k < 3; ++k) box.extend(vertex(triangles_[3 * t + k]));
        spread.extend(centres[t]);
    }
    const auto index = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({box, begin, end - begin});
    if (end - begin <= leaf_size) return index;
    int axis = 0;
    spread.sizes().maxCoeff(&axis);
    const uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                     [&](uint32_t a, uint32_t b) { return centres[a][axis] < centres[b][axis]; });
    nodes_[index].count = 0;
    build(begin, middle, centres);
    const uint32_t right = build(middle, end, centres);
    nodes_[index].first = right;
    return index;
}

std::optional<RayHit> MeshBvh::first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                         double min_distance, double max_distance) const {
    if (nodes_.empty() || !(direction.norm() > 0.0)) return std::nullopt;
    const Eigen::Vector3d d = direction.normalized();
    const Eigen::Vector3d inverse = d.cwiseInverse();
    std::optional<RayHit> best;
    double limit = max_distance;
    std::vector<uint32_t> stack{0};
    stack.reserve(64);
    while (!stack.empty()) {
        const Node& node = nodes_[stack.back()];
        const uint32_t current = stack.back();
        stack.pop_back();
        if (!crosses(node.box, origin, inverse, min_distance, limit)) continue;
        if (node.count == 0) {
            stack.push_back(node.first);
            stack.push_back(current + 1);
            continue;
        }
        for (uint32_t i = node.first; i < node.first + node.count; ++i) {
            const uint32_t t = order_[i];
            // Möller–Trumbore, in double: thin parts and grazing rays need it.
            const Eigen::Vector3d a = vertex(triangles_[3 * t]).cast<double>();
            const Eigen::Vector3d e1 = vertex(triangles_[3 * t + 1]).cast<double>() - a;
            const Eigen::Vector3d e2 = vertex(triangles_[3 * t + 2]).cast<double>() - a;
            const Eigen::Vector3d p = d.cross(e2);
            const double determinant = e1.dot(p);
            if (std::abs(determinant) < 1e-18) continue;
            const Eigen::Vector3d s = origin - a;
            const double u = s.dot(p) / determinant;
            if (u < 0.0 || u > 1.0) continue;
            const Eigen::Vector3d q = s.cross(e1);
            const double v = d.dot(q) / determinant;
            if (v < 0.0 || u + v > 1.0) continue;
            const double distance = e2.dot(q) / determinant;
            if (distance <= min_distance || distance > limit) continue;
            limit = distance;
            best = RayHit{distance, t, e1.cross(e2).normalized()};
        }
    }
    return best;
}

Eigen::AlignedBox3d MeshBvh::bounds() const {
    return nodes_.empty() ? Eigen::AlignedBox3d() : nodes_.front().box.cast<double>();
}

}  // namespace grasp::geometry
