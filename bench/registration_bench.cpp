// object_registration's pipeline on PCL's cluttered milk-carton scene and on synthetic camera scenes of the support
// bracket with known poses: the pose error and time of the plugin's settings against the exhaustive reference in
// the same process (every view searched to its full RANSAC budget, every view refined). Prints the figures in
// docs/performance.md.
#include "registration.hpp"
#include "synthetic_scene.hpp"

#include <grasp/scene/scene_files.hpp>

#include <cstdio>
#include <filesystem>
#include <vector>

using namespace object_registration;

namespace {

struct Case {
    std::string name;
    Model model;
    std::vector<float> scene;
    Eigen::Isometry3d truth;  // model to scene
};

struct Outcome {
    double translation_mm, rotation_deg, fitness, seconds;
};

Outcome run(const Case& c, const Settings& settings) {
    const Result r = register_model(c.model, c.scene, settings, [] { return false; });
    const Eigen::Isometry3d error = c.truth.inverse() * Eigen::Isometry3d(r.model_to_scene.cast<double>());
    return {1000.0 * error.translation().norm(), Eigen::AngleAxisd(error.rotation()).angle() * 180.0 / M_PI, r.fitness,
            r.seconds};
}

}  // namespace

int main(int argc, char** argv) {
    const std::filesystem::path scenes = argc > 1 ? argv[1] : "configs/scenes";
    std::vector<Case> cases;
    {
        std::vector<float> model = grasp::scene::read_point_cloud(scenes / "pcl_milk_clutter/milk.pcd").xyz;
        const Eigen::Isometry3d moved =
            Eigen::Translation3d(0.1, -0.05, 0.2) * Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized());
        for (std::size_t i = 0; i < model.size(); i += 3) {
            Eigen::Map<Eigen::Vector3f> p(&model[i]);
            p = (moved * p.cast<double>()).cast<float>();
        }
        cases.push_back(
            {"milk carton, PCL clutter", cloud_model(model, moved.translation().cast<float>()),
             grasp::scene::read_point_cloud(scenes / "pcl_milk_clutter/milk_cartoon_all_small_clorox.pcd").xyz,
             moved.inverse()});
    }
    const grasp::scene::Mesh mesh = grasp::scene::read_mesh(scenes / "support_bracket_table/support_bracket.stl", 0.1);
    const Model bracket = sample_mesh(mesh.vertices, mesh.triangles, 50000, 1);
    for (const double yaw : {0.0, 60.0, 135.0, 250.0}) {
        SyntheticScene scene;
        scene.object = sample_mesh(mesh.vertices, mesh.triangles, 400000, 7);
        scene.object_to_world =
            Eigen::Translation3d(0.5, 0, 0.02) * Eigen::AngleAxisd(yaw * M_PI / 180, Eigen::Vector3d::UnitZ());
        scene.table_height_m = lowest_point(scene);
        SyntheticCamera camera;
        camera.camera_to_world = look_at({0.5, -0.45, 0.55}, {0.5, 0, 0.06});
        char name[64];
        std::snprintf(name, sizeof name, "bracket, synthetic, yaw %.0f", yaw);
        cases.push_back(
            {name, bracket, render(scene, camera), camera.camera_to_world.inverse() * scene.object_to_world});
    }
    Settings reference;
    reference.ransac_accept_fraction = 2.0;  // never accepted early
    reference.refined_views = 1000;          // every view refined
    std::printf("%-28s %30s %30s %9s\n", "case", "plugin: mm / deg / fitness / s", "reference: mm / deg / fitness / s",
                "speed-up");
    double plugin_total = 0, reference_total = 0;
    for (const Case& c : cases) {
        const Outcome ours = run(c, Settings{});
        const Outcome slow = run(c, reference);
        plugin_total += ours.seconds;
        reference_total += slow.seconds;
        std::printf("%-28s %7.1f %6.2f %5.2f%s %6.2f %7.1f %6.2f %5.2f%s %6.2f %8.1fx\n", c.name.c_str(),
                    ours.translation_mm, ours.rotation_deg, ours.fitness, ours.fitness < 0.6 ? "*" : " ", ours.seconds,
                    slow.translation_mm, slow.rotation_deg, slow.fitness, slow.fitness < 0.6 ? "*" : " ", slow.seconds,
                    slow.seconds / ours.seconds);
    }
    std::printf(
        "total: plugin %.1f s, reference %.1f s, %.1fx  (* below min_fitness 0.6: the plugin answers \"not found\")\n",
        plugin_total, reference_total, reference_total / plugin_total);
}
