// What synthesis asks of an object's triangle mesh besides ray casting: points sampled uniformly by area with their
// face's outward normal (counter-clockwise winding seen from outside), the centre of mass (the enclosed volume's
// for a closed mesh, the surface's otherwise) and the radius about it. Read-only after construction.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <vector>

namespace grasp::geometry {

struct SurfacePoint {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;  // unit, outward
};

class MeshSurface {
public:
    // Throws std::invalid_argument when the mesh has no area.
    MeshSurface(const std::vector<float>& vertices, const std::vector<uint32_t>& triangles);

    SurfacePoint sample(std::mt19937_64& random) const;

    const Eigen::Vector3d& centre_of_mass() const { return centre_of_mass_; }
    double radius() const { return radius_; }  // the farthest vertex from the centre of mass
    const Eigen::AlignedBox3d& bounds() const { return bounds_; }
    double area() const { return cumulative_area_.back(); }
    double volume() const { return volume_; }  // 0 for an open mesh

private:
    Eigen::Vector3d corner(std::size_t face, int k) const;

    std::vector<float> vertices_;
    std::vector<uint32_t> triangles_;
    std::vector<double> cumulative_area_;
    Eigen::Vector3d centre_of_mass_ = Eigen::Vector3d::Zero();
    double radius_ = 0.0;
    double volume_ = 0.0;
    Eigen::AlignedBox3d bounds_;
};

}  // namespace grasp::geometry
