// The registration pipeline on real data (PCL's cluttered milk-carton scene) and on synthetic camera scenes whose
// true pose is known. Each test prints the pose error it measured.
#include "plugin_harness.hpp"
#include "registration.hpp"
#include "synthetic_scene.hpp"

#include <grasp/scene/scene_files.hpp>

#include <gtest/gtest.h>

#include <cstdio>

using namespace object_registration;

namespace {

struct PoseError {
    double translation_m;
    double rotation_deg;
};

// How far `found` is from `truth`, both model-to-scene.
PoseError error_of(const Eigen::Matrix4f& found, const Eigen::Isometry3d& truth) {
    const Eigen::Isometry3d difference = truth.inverse() * Eigen::Isometry3d(found.cast<double>());
    return {difference.translation().norm(), Eigen::AngleAxisd(difference.rotation()).angle() * 180.0 / M_PI};
}

std::filesystem::path shipped(const std::string& name) {
    return grasp::harness::source_dir() / "configs" / "scenes" / name;
}

const auto never = [] { return false; };

Model bracket_model(std::size_t samples, unsigned seed) {
    const grasp::scene::Mesh mesh = grasp::scene::read_mesh(shipped("support_bracket_table/support_bracket.stl"), 0.1);
    return sample_mesh(mesh.vertices, mesh.triangles, samples, seed);
}

struct Placed {
    SyntheticScene scene;
    SyntheticCamera camera;
    Eigen::Isometry3d model_to_camera() const { return camera.camera_to_world.inverse() * scene.object_to_world; }
};

Placed bracket_scene(const Eigen::Vector3d& position, double yaw_deg, const Eigen::Vector3d& eye, unsigned seed) {
    Placed placed;
    placed.scene.object = bracket_model(400000, seed + 100);  // other samples than the model's
    placed.scene.object_to_world =
        Eigen::Translation3d(position) * Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ());
    placed.scene.table_height_m = lowest_point(placed.scene);
    placed.scene.seed = seed;
    placed.camera.camera_to_world = look_at(eye, position + Eigen::Vector3d(0, 0, 0.04));
    return placed;
}

}  // namespace

TEST(Registration, FindsTheMilkCartonInPclsClutteredScene) {
    // milk.pcd is cut from the scene, so it sits where it is in the scene: moved by `moved`, the registration
    // must find moved⁻¹.
    const std::vector<float> scene =
        grasp::scene::read_point_cloud(shipped("pcl_milk_clutter/milk_cartoon_all_small_clorox.pcd")).xyz;
    std::vector<float> model_xyz = grasp::scene::read_point_cloud(shipped("pcl_milk_clutter/milk.pcd")).xyz;
    const Eigen::Isometry3d moved =
        Eigen::Translation3d(0.1, -0.05, 0.2) * Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized());
    for (std::size_t i = 0; i < model_xyz.size(); i += 3) {
        Eigen::Map<Eigen::Vector3f> p(&model_xyz[i]);
        p = (moved * p.cast<double>()).cast<float>();
    }
    // The model cloud was taken by the scene's camera, at the origin before the move.
    const Result result = register_model(cloud_model(model_xyz, (moved * Eigen::Vector3d::Zero()).cast<float>()), scene,
                                         Settings{}, never);
    const PoseError error = error_of(result.model_to_scene, moved.inverse());
    std::printf("milk carton in clutter: %.1f mm, %.2f deg, fitness %.2f, RMSE %.1f mm, %d iterations, %.2f s\n",
                1000 * error.translation_m, error.rotation_deg, result.fitness, 1000 * result.rmse_m,
                result.ransac_iterations, result.seconds);
    ASSERT_TRUE(result.coarse_found);
    EXPECT_LT(error.translation_m, 0.01);
    EXPECT_LT(error.rotation_deg, 3.0);
    EXPECT_GT(result.fitness, 0.6);
}

TEST(Registration, RecoversKnownPosesInSyntheticScenes) {
    const Model model = bracket_model(50000, 1);
    const struct {
        Eigen::Vector3d position;
        double yaw_deg;
        Eigen::Vector3d eye;
    } cases[] = {
        {{0.5, 0.0, 0.02}, 0.0, {0.5, -0.45, 0.55}},
        {{0.3, 0.2, 0.0}, 60.0, {0.0, -0.3, 0.6}},
        {{0.6, -0.1, 0.1}, 135.0, {0.9, 0.3, 0.7}},
        {{0.4, 0.1, 0.05}, 250.0, {0.4, -0.5, 0.8}},
    };
    unsigned seed = 1;
    for (const auto& c : cases) {
        const Placed placed = bracket_scene(c.position, c.yaw_deg, c.eye, seed++);
        const Result result = register_model(model, render(placed.scene, placed.camera), Settings{}, never);
        const PoseError error = error_of(result.model_to_scene, placed.model_to_camera());
        std::printf("bracket at yaw %5.1f deg: %.1f mm, %.2f deg, fitness %.2f, RMSE %.1f mm, %d iterations, %.2f s\n",
                    c.yaw_deg, 1000 * error.translation_m, error.rotation_deg, result.fitness, 1000 * result.rmse_m,
                    result.ransac_iterations, result.seconds);
        EXPECT_TRUE(result.coarse_found) << "yaw " << c.yaw_deg;
        EXPECT_LT(error.translation_m, 0.005) << "yaw " << c.yaw_deg;
        EXPECT_LT(error.rotation_deg, 2.0) << "yaw " << c.yaw_deg;
        EXPECT_GT(result.fitness, 0.6) << "yaw " << c.yaw_deg;  // the plugin's default min_fitness
    }
}

TEST(Registration, AnAbsentObjectHasALowFitness) {
    Placed placed = bracket_scene({0.5, 0.0, 0.02}, 0.0, {0.5, -0.45, 0.55}, 3);
    placed.scene.object.points.clear();  // the table and the distractor box only
    const Result result =
        register_model(bracket_model(50000, 1), render(placed.scene, placed.camera), Settings{}, never);
    std::printf("no bracket in the scene: fitness %.2f\n", result.fitness);
    EXPECT_LT(result.fitness, 0.5);
}

TEST(Registration, StopsWhenCancelled) {
    const Placed placed = bracket_scene({0.5, 0.0, 0.02}, 0.0, {0.5, -0.45, 0.55}, 4);
    EXPECT_THROW(
        register_model(bracket_model(20000, 1), render(placed.scene, placed.camera), Settings{}, [] { return true; }),
        Cancelled);
}

TEST(Registration, RefusesAScenePlaneOnly) {
    Placed placed = bracket_scene({0.5, 0.0, 0.02}, 0.0, {0.5, -0.45, 0.55}, 5);
    placed.scene.object.points.clear();
    placed.scene.distractor_offset = {5, 5, 0};  // out of sight
    try {
        register_model(bracket_model(20000, 1), render(placed.scene, placed.camera), Settings{}, never);
        FAIL() << "registered against an empty table";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("the scene has"), std::string::npos) << e.what();
    }
}

TEST(Registration, MeshSamplesLieOnTheSurfaceWithOutwardNormals) {
    // A unit cube centred at the origin, counter-clockwise seen from outside.
    const std::vector<float> v{-0.5f, -0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f, 0.5f, -0.5f, -0.5f, 0.5f, -0.5f,
                               -0.5f, -0.5f, 0.5f,  0.5f, -0.5f, 0.5f,  0.5f, 0.5f, 0.5f,  -0.5f, 0.5f, 0.5f};
    const std::vector<uint32_t> t{0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                  1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    const Model model = sample_mesh(v, t, 3000, 9);
    ASSERT_EQ(model.points.size(), 3000u);
    for (const auto& p : model.points) {
        const Eigen::Vector3f x = p.getVector3fMap();
        EXPECT_NEAR(x.cwiseAbs().maxCoeff(), 0.5f, 1e-5f);
        EXPECT_GT(p.getNormalVector3fMap().dot(x), 0.0f);  // outward
    }
}
