// make-registration-scene: writes a synthetic depth-camera scene of a mesh standing on a table (see
// synthetic_scene.hpp) as a binary-compressed PCD in the camera's frame, and prints the camera's pose in the world
// for object_registration's camera_to_world. The demo's shipped scene was made with it.
#include "synthetic_scene.hpp"

#include <grasp/scene/scene_files.hpp>

#include <CLI/CLI.hpp>
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <exception>
#include <filesystem>

namespace {

Eigen::Vector3d vector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Writes a synthetic depth-camera scene of a mesh on a table, in the camera's frame."};
    std::string model;
    double scale = 1.0;
    std::vector<double> object{0, 0, 0}, eye{0, -0.5, 0.5}, target{0, 0, 0};
    double yaw_deg = 0.0;
    double noise = 0.001;
    unsigned seed = 1;
    std::string output;
    app.add_option("--model", model, "the object's mesh (PLY, STL, OBJ)")->required()->check(CLI::ExistingFile);
    app.add_option("--scale", scale, "to metres");
    app.add_option("--object", object, "the object frame's position in the world")->expected(3);
    app.add_option("--yaw", yaw_deg, "the object's rotation about the world's z, degrees");
    app.add_option("--eye", eye, "the camera's position in the world")->expected(3);
    app.add_option("--target", target, "the point the camera looks at")->expected(3);
    app.add_option("--noise", noise, "depth noise, metres (standard deviation)");
    app.add_option("--seed", seed);
    app.add_option("--output", output, "the PCD to write")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        const grasp::scene::Mesh mesh = grasp::scene::read_mesh(model, scale);
        object_registration::SyntheticScene scene;
        scene.object = object_registration::sample_mesh(mesh.vertices, mesh.triangles, 400000, seed);
        scene.object_to_world =
            Eigen::Translation3d(vector3(object)) * Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ());
        scene.table_height_m = object_registration::lowest_point(scene);
        scene.seed = seed;
        object_registration::SyntheticCamera camera;
        camera.camera_to_world = object_registration::look_at(vector3(eye), vector3(target));
        camera.depth_noise_m = noise;
        const std::vector<float> xyz = object_registration::render(scene, camera);
        pcl::PointCloud<pcl::PointXYZ> cloud;
        for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) cloud.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
        const std::filesystem::path temporary = output + ".partial";
        if (pcl::io::savePCDFileBinaryCompressed(temporary.string(), cloud) != 0) {
            std::fprintf(stderr, "make-registration-scene: %s: cannot write\n", output.c_str());
            return 1;
        }
        std::filesystem::rename(temporary, output);
        const Eigen::Quaterniond q(camera.camera_to_world.rotation());
        const Eigen::Vector3d p = camera.camera_to_world.translation();
        std::printf(
            "%s: %zu points, table at z = %.4f\ncamera_to_world: {position: [%.6f, %.6f, %.6f], "
            "orientation: [%.9f, %.9f, %.9f, %.9f]}\n",
            output.c_str(), cloud.size(), scene.table_height_m, p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make-registration-scene: %s\n", e.what());
        return 1;
    }
}
