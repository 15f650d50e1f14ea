#include "synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace object_registration {
namespace {

// Surface samples in the world frame; a z-buffer keeps the nearest per pixel, so they must be denser than pixels.
void add_box(std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& min, const Eigen::Vector3d& max,
             double step) {
    for (double x = min.x(); x <= max.x(); x += step) {
        for (double y = min.y(); y <= max.y(); y += step) {
            points.emplace_back(x, y, max.z());
            for (double z = min.z(); z <= max.z(); z += step) {
                if (x == min.x() || y == min.y() || x + step > max.x() || y + step > max.y())
                    points.emplace_back(x, y, z);
            }
        }
    }
}

}  // namespace

double lowest_point(const SyntheticScene& scene) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& p : scene.object.points) {
        lowest = std::min(lowest, (scene.object_to_world * p.getVector3fMap().cast<double>()).z());
    }
    return lowest;
}

std::vector<float> render(const SyntheticScene& scene, const SyntheticCamera& camera) {
    std::vector<Eigen::Vector3d> world;
    for (const auto& p : scene.object.points)
        world.push_back(scene.object_to_world * p.getVector3fMap().cast<double>());
    const Eigen::Vector3d centre = scene.object_to_world.translation();
    const double step = 0.0015;
    for (double x = -scene.table_half_size_m; x <= scene.table_half_size_m; x += step) {
        for (double y = -scene.table_half_size_m; y <= scene.table_half_size_m; y += step) {
            world.emplace_back(centre.x() + x, centre.y() + y, scene.table_height_m);
        }
    }
    const Eigen::Vector3d base = centre + scene.distractor_offset;
    add_box(world, {base.x() - 0.03, base.y() - 0.03, scene.table_height_m},
            {base.x() + 0.03, base.y() + 0.03, scene.table_height_m + 0.1}, step);

    const Eigen::Isometry3d world_to_camera = camera.camera_to_world.inverse();
    for (Eigen::Vector3d& w : world) w = world_to_camera * w;
    const std::vector<Eigen::Vector3d> visible = visible_points(world, camera.pinhole);
    std::mt19937 random(scene.seed);
    std::normal_distribution<double> noise(0.0, camera.depth_noise_m);
    std::vector<float> xyz;
    for (const Eigen::Vector3d& c : visible) {
        const Eigen::Vector3d noisy = c * (1.0 + noise(random) / c.norm());  // along the viewing ray
        xyz.insert(xyz.end(),
                   {static_cast<float>(noisy.x()), static_cast<float>(noisy.y()), static_cast<float>(noisy.z())});
    }
    return xyz;
}

}  // namespace object_registration
