#include "grasp/geometry/mesh_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grasp::geometry {

MeshSurface::MeshSurface(const std::vector<float>& vertices, const std::vector<uint32_t>& triangles) :
    vertices_(vertices), triangles_(triangles) {
    if (vertices_.size() % 3 != 0 || triangles_.size() % 3 != 0) {
        throw std::invalid_argument("a mesh needs xyz vertex triplets and index triplets");
    }
    const auto vertex_count = vertices_.size() / 3;
    if (std::any_of(triangles_.begin(), triangles_.end(), [&](uint32_t i) { return i >= vertex_count; })) {
        throw std::invalid_argument("a triangle refers to a vertex the mesh does not have");
    }
    double total = 0.0;
    double volume = 0.0;
    Eigen::Vector3d volume_moment = Eigen::Vector3d::Zero();
    Eigen::Vector3d area_moment = Eigen::Vector3d::Zero();
    cumulative_area_.reserve(triangles_.size() / 3);
    for (std::size_t f = 0; f < triangles_.size() / 3; ++f) {
        const Eigen::Vector3d a = corner(f, 0), b = corner(f, 1), c = corner(f, 2);
        double area = 0.5 * (b - a).cross(c - a).norm();
        if (!std::isfinite(area)) area = 0.0;
        total += area;
        cumulative_area_.push_back(total);
        area_moment += area * (a + b + c) / 3.0;
        const double tetrahedron = a.dot(b.cross(c)) / 6.0;
        volume += tetrahedron;
        volume_moment += tetrahedron * (a + b + c) / 4.0;
    }
    if (cumulative_area_.empty() || !(total > 0.0)) throw std::invalid_argument("the object model has no surface area");
    for (std::size_t v = 0; v < vertex_count; ++v) {
        bounds_.extend(Eigen::Map<const Eigen::Vector3f>(&vertices_[3 * v]).cast<double>());
    }
    // A closed mesh's signed volume is its volume; an open one (a scan, a sheet) has next to none.
    const bool closed = std::abs(volume) > 1e-6 * bounds_.sizes().prod();
    volume_ = closed ? std::abs(volume) : 0.0;
    centre_of_mass_ = closed ? Eigen::Vector3d(volume_moment / volume) : Eigen::Vector3d(area_moment / total);
    for (std::size_t v = 0; v < vertex_count; ++v) {
        radius_ = std::max(
            radius_, (Eigen::Map<const Eigen::Vector3f>(&vertices_[3 * v]).cast<double>() - centre_of_mass_).norm());
    }
}

Eigen::Vector3d MeshSurface::corner(std::size_t face, int k) const {
    return Eigen::Map<const Eigen::Vector3f>(&vertices_[3 * triangles_[3 * face + static_cast<std::size_t>(k)]])
        .cast<double>();
}

SurfacePoint MeshSurface::sample(std::mt19937_64& random) const {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double pick = unit(random) * cumulative_area_.back();
    const auto face = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), pick) -
                                 cumulative_area_.begin()),
        cumulative_area_.size() - 1);
    const Eigen::Vector3d a = corner(face, 0), b = corner(face, 1), c = corner(face, 2);
    double u = unit(random);
    double v = unit(random);
    if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
    }
    return {a + u * (b - a) + v * (c - a), (b - a).cross(c - a).normalized()};
}

}  // namespace grasp::geometry
