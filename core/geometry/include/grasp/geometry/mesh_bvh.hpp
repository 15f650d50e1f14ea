// Ray casting against a triangle mesh through a bounding-volume hierarchy (axis-aligned boxes, median splits):
// what synthesis asks of an object's mesh (the antipodal partner of a surface point, whether a finger's path is
// clear). Built once per mesh, then read-only and safe to share between threads.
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

class MeshBvh {
public:
    // `vertices` xyz triplets, `triangles` index triplets; degenerate triangles are kept but never hit.
    MeshBvh(std::vector<float> vertices, std::vector<uint32_t> triangles);

    // The nearest hit with distance in (min_distance, max_distance], or none. `direction` need not be unit.
    std::optional<RayHit> first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double min_distance = 0.0,
                                    double max_distance = std::numeric_limits<double>::infinity()) const;

    std::size_t triangle_count() const { return triangles_.size() / 3; }
    Eigen::AlignedBox3d bounds() const;

private:
    struct Node {
        Eigen::AlignedBox3f box;
        uint32_t first = 0;  // a leaf's first triangle in order_, or an inner node's right child (left is next)
        uint32_t count = 0;  // triangles in a leaf, 0 for an inner node
    };
    uint32_t build(uint32_t begin, uint32_t end, const std::vector<Eigen::Vector3f>& centres);
    Eigen::Map<const Eigen::Vector3f> vertex(uint32_t index) const;

    std::vector<float> vertices_;
    std::vector<uint32_t> triangles_;
    std::vector<uint32_t> order_;  // triangle indices, grouped by leaf
    std::vector<Node> nodes_;
};

}  // namespace grasp::geometry
