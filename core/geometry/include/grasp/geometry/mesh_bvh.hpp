// Ray casting and box overlap against a triangle mesh through a bounding-volume hierarchy (axis-aligned boxes, median
// splits): what synthesis asks of an object's mesh (the antipodal partner of a surface point, whether the volume a
// finger sweeps is clear). Built once per mesh, then read-only and safe to share between threads.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace grasp::geometry {

struct RayHit {
    double distance;  // along the (unit) direction
    uint32_t triangle;
    Eigen::Vector3d normal;  // the triangle's, by its winding (counter-clockwise is outward)
};

// A box in the mesh's frame: its centre, its axes (orthonormal columns) and its half extents along them.
struct OrientedBox {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

class MeshBvh {
public:
    // `vertices` xyz triplets, `triangles` index triplets; degenerate triangles are kept but never hit.
    MeshBvh(std::vector<float> vertices, std::vector<uint32_t> triangles);

    // The nearest hit with distance in (min_distance, max_distance], or none. `direction` need not be unit.
    std::optional<RayHit> first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double min_distance = 0.0,
                                    double max_distance = std::numeric_limits<double>::infinity()) const;

    // Whether a triangle meets the box (touching counts): the separating-axis test on each triangle the hierarchy's
    // boxes do not rule out. Only the surface counts, so a box wholly inside a closed mesh meets nothing.
    bool overlaps(const OrientedBox& box) const;

    std::size_t triangle_count() const { return triangles_.size() / 3; }
    Eigen::AlignedBox3d bounds() const;

private:
    struct Node {
        Eigen::AlignedBox3f box;
        uint32_t first = 0;  // a leaf's first triangle in order_, or an inner node's right child (left is next)
        uint32_t count = 0;  // triangles in a leaf, 0 for an inner node
    };
    uint32_t build(uint32_t begin, uint32_t end, const std::vector<Eigen::Vector3f>& centres);
    // Depth first through the nodes `enter` lets in, calling `triangle` on each triangle of their leaves until it
    // returns true (then so does this).
    template <typename Enter, typename Triangle>
    bool visit(const Enter& enter, const Triangle& triangle) const {
        if (nodes_.empty()) return false;
        std::vector<uint32_t> stack{0};
        stack.reserve(64);
        while (!stack.empty()) {
            const uint32_t current = stack.back();
            const Node& node = nodes_[current];
            stack.pop_back();
            if (!enter(node)) continue;
            if (node.count == 0) {
                stack.push_back(node.first);
                stack.push_back(current + 1);
                continue;
            }
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                if (triangle(order_[i])) return true;
            }
        }
        return false;
    }
    Eigen::Map<const Eigen::Vector3f> vertex(uint32_t index) const;

    std::vector<float> vertices_;
    std::vector<uint32_t> triangles_;
    std::vector<uint32_t> order_;  // triangle indices, grouped by leaf
    std::vector<Node> nodes_;
};

}  // namespace grasp::geometry
