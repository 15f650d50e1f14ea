#include "grasp/geometry/mesh_bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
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

// The separating-axis test of a triangle (in the box's frame) against a box centred on the origin: the box's three
// face normals, the triangle's normal and the nine edge-by-edge cross products (Akenine-Möller's test).
bool triangle_meets_box(const std::array<Eigen::Vector3d, 3>& v, const Eigen::Vector3d& half) {
    const auto separates = [&](const Eigen::Vector3d& axis) {
        const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
        const double r = half.dot(axis.cwiseAbs());
        return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
    };
    for (int axis = 0; axis < 3; ++axis) {
        if (separates(Eigen::Vector3d::Unit(axis))) return false;
    }
    const std::array<Eigen::Vector3d, 3> edges{v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    const Eigen::Vector3d normal = edges[0].cross(edges[1]);
    if (normal.squaredNorm() > 0.0 && separates(normal)) return false;
    for (int axis = 0; axis < 3; ++axis) {
        for (const Eigen::Vector3d& edge : edges) {
            const Eigen::Vector3d across = Eigen::Vector3d::Unit(axis).cross(edge);
            if (across.squaredNorm() > 1e-30 && separates(across)) return false;
        }
    }
    return true;
}

// Whether one of the box's own axes separates it from a node's axis-aligned box. With the world's axes (the bounds'
// test) these are six of the fifteen separating axes of two boxes: enough to cull the nodes beside a long, oblique
// box (a finger's sweep), whose own bounds take in most of the mesh.
bool apart_along_box_axes(const Eigen::AlignedBox3f& node, const OrientedBox& box) {
    const Eigen::Vector3d centre = node.center().cast<double>() - box.centre;
    const Eigen::Vector3d half = 0.5 * node.sizes().cast<double>();
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis = box.axes.col(k);
        if (std::abs(axis.dot(centre)) > half.dot(axis.cwiseAbs()) + box.half_extents[k]) return true;
    }
    return false;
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
    visit([&](const Node& node) { return crosses(node.box, origin, inverse, min_distance, limit); },
          [&](uint32_t t) {
              // Möller–Trumbore, in double: thin parts and grazing rays need it.
              const Eigen::Vector3d a = vertex(triangles_[3 * t]).cast<double>();
              const Eigen::Vector3d e1 = vertex(triangles_[3 * t + 1]).cast<double>() - a;
              const Eigen::Vector3d e2 = vertex(triangles_[3 * t + 2]).cast<double>() - a;
              const Eigen::Vector3d p = d.cross(e2);
              const double determinant = e1.dot(p);
              if (std::abs(determinant) < 1e-18) return false;
              const Eigen::Vector3d s = origin - a;
              const double u = s.dot(p) / determinant;
              if (u < 0.0 || u > 1.0) return false;
              const Eigen::Vector3d q = s.cross(e1);
              const double v = d.dot(q) / determinant;
              if (v < 0.0 || u + v > 1.0) return false;
              const double distance = e2.dot(q) / determinant;
              if (distance <= min_distance || distance > limit) return false;
              limit = distance;
              best = RayHit{distance, t, e1.cross(e2).normalized()};
              return false;  // a nearer hit may follow
          });
    return best;
}

bool MeshBvh::overlaps(const OrientedBox& box) const {
    const Eigen::Vector3d reach = box.axes.cwiseAbs() * box.half_extents;  // the box's own bounds, about its centre
    const Eigen::AlignedBox3f bounds((box.centre - reach).cast<float>(), (box.centre + reach).cast<float>());
    return visit([&](const Node& node) { return node.box.intersects(bounds) && !apart_along_box_axes(node.box, box); },
                 [&](uint32_t t) {
                     std::array<Eigen::Vector3d, 3> in_box;
                     for (int k = 0; k < 3; ++k) {
                         in_box[static_cast<std::size_t>(k)] =
                             box.axes.transpose() * (vertex(triangles_[3 * t + k]).cast<double>() - box.centre);
                     }
                     return triangle_meets_box(in_box, box.half_extents);
                 });
}

Eigen::AlignedBox3d MeshBvh::bounds() const {
    return nodes_.empty() ? Eigen::AlignedBox3d() : nodes_.front().box.cast<double>();
}

}  // namespace grasp::geometry
