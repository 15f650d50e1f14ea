#include "model_views.hpp"

#include <cmath>
#include <limits>

namespace object_registration {

std::vector<Eigen::Vector3d> visible_points(const std::vector<Eigen::Vector3d>& points, const Pinhole& camera) {
    const auto pixels = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
    std::vector<Eigen::Vector3d> nearest(pixels, Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()));
    for (const Eigen::Vector3d& c : points) {
        if (!(c.z() > 0.01)) continue;
        const long u = std::lround(camera.focal_px * c.x() / c.z() + 0.5 * camera.width);
        const long v = std::lround(camera.focal_px * c.y() / c.z() + 0.5 * camera.height);
        if (u < 0 || v < 0 || u >= camera.width || v >= camera.height) continue;
        Eigen::Vector3d& slot =
            nearest[static_cast<std::size_t>(v) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(u)];
        if (c.z() < slot.z()) slot = c;
    }
    std::vector<Eigen::Vector3d> visible;
    for (const Eigen::Vector3d& c : nearest) {
        if (std::isfinite(c.z())) visible.push_back(c);
    }
    return visible;
}

Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
    const Eigen::Vector3d forward = (target - eye).normalized();
    const Eigen::Vector3d up = std::abs(forward.z()) > 0.99 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d right = forward.cross(up).normalized();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() << right, forward.cross(right), forward;
    pose.translation() = eye;
    return pose;
}

std::vector<ModelView> model_views(const pcl::PointCloud<pcl::PointNormal>& surface, double pixel_m) {
    if (surface.empty()) return {};
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : surface) centre += p.getVector3fMap().cast<double>();
    centre /= static_cast<double>(surface.size());
    double radius = 0.0;
    for (const auto& p : surface) radius = std::max(radius, (p.getVector3fMap().cast<double>() - centre).norm());
    const double distance = 3.0 * radius;
    Pinhole camera;
    camera.focal_px = distance / pixel_m;
    camera.width = camera.height = static_cast<int>(std::ceil(2.2 * radius / pixel_m)) + 2;
    // The icosahedron's 12 vertices and the dodecahedron's 20: every direction within 21° of a view.
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0, iphi = 1.0 / phi;
    std::vector<Eigen::Vector3d> directions;
    for (const double a : {-1.0, 1.0}) {
        for (const double b : {-1.0, 1.0}) {
            directions.insert(directions.end(), {{0, a, b * phi}, {a, b * phi, 0}, {a * phi, 0, b}});
            directions.insert(directions.end(),
                              {{0, a * iphi, b * phi}, {a * iphi, b * phi, 0}, {a * phi, 0, b * iphi}});
            for (const double c : {-1.0, 1.0}) directions.emplace_back(a, b, c);
        }
    }
    std::vector<ModelView> views;
    for (const Eigen::Vector3d& direction : directions) {
        const Eigen::Vector3d eye = centre + distance * direction.normalized();
        const Eigen::Isometry3d camera_pose = look_at(eye, centre);
        const Eigen::Isometry3d to_camera = camera_pose.inverse();
        std::vector<Eigen::Vector3d> in_camera;
        in_camera.reserve(surface.size());
        for (const auto& p : surface) in_camera.push_back(to_camera * p.getVector3fMap().cast<double>());
        ModelView view;
        view.eye = eye.cast<float>();
        for (const Eigen::Vector3d& c : visible_points(in_camera, camera)) {
            const Eigen::Vector3f m = (camera_pose * c).cast<float>();
            view.xyz.insert(view.xyz.end(), {m.x(), m.y(), m.z()});
        }
        views.push_back(std::move(view));
    }
    return views;
}

}  // namespace object_registration
