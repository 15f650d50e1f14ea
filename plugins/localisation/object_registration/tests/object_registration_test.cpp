// The object_registration plugin through the core's loader, as graspd calls it: the shipped demo scene answers
// the bracket's pose in the world, readiness says "registering" until the first result, a scene without the
// object is "not found", a rewritten scene file is registered again, and broken configurations are refused.
#include "plugin_harness.hpp"
#include "synthetic_scene.hpp"

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/scene/scene_files.hpp>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <array>
#include <thread>

namespace {

using namespace grasp;
using nlohmann::json;

const std::filesystem::path demo_dir = harness::source_dir() / "configs" / "scenes" / "support_bracket_table";

// The demo's own configuration, with absolute paths.
json demo_config() {
    const auto file = demo_dir / "object_registration.yaml";
    json config = config::yaml_to_json(config::load_yaml_file(file), file).json;
    for (const char* key : {"model", "scene_file"}) config[key] = (demo_dir / config[key].get<std::string>()).string();
    return config;
}

struct Answer {
    grasp_status status;
    grasp_pose_result pose;
    std::string message;
};

const grasp_localisation_interface& localisation(const plugins::PluginInstance& i) {
    return i.interface<grasp_localisation_interface>(GRASP_LOCALISATION_INTERFACE_ID);
}

Answer ask(const plugins::PluginInstance& instance, double timeout_s) {
    std::array<char, 512> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_pose_request request{sizeof(grasp_pose_request), 0, timeout_s, 0.0};
    Answer answer{};
    answer.status = localisation(instance).get_pose(instance.raw(), &request, &answer.pose, &message);
    answer.message = text.data();
    return answer;
}

Answer readiness(const plugins::PluginInstance& instance) {
    std::array<char, 512> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    Answer answer{};
    answer.status = localisation(instance).check_ready(instance.raw(), &message);
    answer.message = text.data();
    return answer;
}

void write_scene(const std::filesystem::path& file, const Eigen::Vector3d& object_position) {
    const grasp::scene::Mesh mesh = grasp::scene::read_mesh(demo_dir / "support_bracket.stl", 0.1);
    object_registration::SyntheticScene scene;
    scene.object = object_registration::sample_mesh(mesh.vertices, mesh.triangles, 400000, 5);
    scene.object_to_world = Eigen::Translation3d(object_position);
    scene.table_height_m = object_registration::lowest_point(scene);
    object_registration::SyntheticCamera camera;
    camera.camera_to_world = object_registration::look_at({0.5, -0.45, 0.55}, {0.5, 0.0, 0.06});
    const std::vector<float> xyz = object_registration::render(scene, camera);
    pcl::PointCloud<pcl::PointXYZ> cloud;
    for (std::size_t i = 0; i < xyz.size(); i += 3) cloud.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
    const auto partial = file.string() + ".partial";
    ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(partial, cloud), 0);
    std::filesystem::rename(partial, file);
}

}  // namespace

TEST(ObjectRegistration, AnswersTheBracketsPoseInTheWorldFromTheDemoScene) {
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, demo_config());
    const Answer answer = ask(*instance, 60.0);
    ASSERT_EQ(answer.status, GRASP_OK) << answer.message;
    const Eigen::Vector3d position(answer.pose.pose.position[0], answer.pose.pose.position[1],
                                   answer.pose.pose.position[2]);
    const Eigen::Quaterniond q(answer.pose.pose.orientation[3], answer.pose.pose.orientation[0],
                               answer.pose.pose.orientation[1], answer.pose.pose.orientation[2]);
    const double position_error = (position - Eigen::Vector3d(0.5, 0.0, 0.02)).norm();
    const double angle_error_deg = q.angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / M_PI;
    std::printf("demo scene: %.1f mm, %.2f deg from the truth, quality %.2f\n", 1000 * position_error, angle_error_deg,
                answer.pose.quality);
    EXPECT_LT(position_error, 0.005);
    EXPECT_LT(angle_error_deg, 2.0);
    EXPECT_GE(answer.pose.quality, 0.5);
    EXPECT_EQ(readiness(*instance).status, GRASP_OK);
}

TEST(ObjectRegistration, IsNotReadyWhileRegisteringAndTimesOutPolitely) {
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, demo_config());
    const Answer early = readiness(*instance);
    EXPECT_EQ(early.status, GRASP_ERROR_NOT_READY);
    EXPECT_NE(early.message.find("registering"), std::string::npos) << early.message;
    const Answer hurried = ask(*instance, 0.01);
    EXPECT_EQ(hurried.status, GRASP_ERROR_TIMEOUT);
    EXPECT_NE(hurried.message.find("registering"), std::string::npos) << hurried.message;
}

// With a million RANSAC iterations per view the registration takes minutes, so a destroy that returns within 20 s
// stopped it (between stages, or between chunks of 1,000 iterations) on any machine; one that waited for the
// registration to finish would not. Still registering just before the destroy: it cannot have finished on its own.
TEST(ObjectRegistration, DestroyedMidwayItStopsItsRegistration) {
    json config = demo_config();
    config["ransac_iterations"] = 1000000;
    auto instance = harness::make_instance(GRASP_PLUGIN_FILE, config);
    const Answer before = readiness(*instance);
    ASSERT_EQ(before.status, GRASP_ERROR_NOT_READY);
    ASSERT_NE(before.message.find("registering"), std::string::npos) << before.message;
    const auto start = std::chrono::steady_clock::now();
    instance.reset();
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

TEST(ObjectRegistration, ASceneWithoutTheObjectIsNotFound) {
    json config = demo_config();
    config["scene_file"] =
        (harness::source_dir() / "configs/scenes/pcl_milk_clutter/milk_cartoon_all_small_clorox.pcd").string();
    config.erase("camera_to_world");
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, config);
    const Answer answer = ask(*instance, 60.0);
    EXPECT_EQ(answer.status, GRASP_ERROR_NOT_READY);
    EXPECT_NE(answer.message.find("object not found"), std::string::npos) << answer.message;
}

TEST(ObjectRegistration, ARewrittenSceneFileIsRegisteredAgain) {
    harness::TemporaryFolder folder;
    const auto scene = folder.path() / "capture.pcd";
    write_scene(scene, {0.5, 0.0, 0.02});
    json config = demo_config();
    config["scene_file"] = scene.string();
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, config);
    const Answer first = ask(*instance, 60.0);
    ASSERT_EQ(first.status, GRASP_OK) << first.message;
    EXPECT_NEAR(first.pose.pose.position[1], 0.0, 0.005);
    write_scene(scene, {0.5, 0.06, 0.02});  // the part was moved 6 cm along y, and a new capture written
    const Answer second = ask(*instance, 60.0);
    ASSERT_EQ(second.status, GRASP_OK) << second.message;
    EXPECT_NEAR(second.pose.pose.position[1], 0.06, 0.005);
    EXPECT_GT(second.pose.timestamp_s, first.pose.timestamp_s);
}

TEST(ObjectRegistration, AMissingSceneFileIsNamedWhenNotReady) {
    json config = demo_config();
    config["scene_file"] = "/nonexistent/capture.pcd";
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, config);
    const Answer answer = readiness(*instance);
    EXPECT_EQ(answer.status, GRASP_ERROR_NOT_READY);
    EXPECT_NE(answer.message.find("/nonexistent/capture.pcd"), std::string::npos) << answer.message;
}

TEST(ObjectRegistration, RefusesBrokenConfigurations) {
    const auto refused = [](json config) -> std::string {
        try {
            harness::make_instance(GRASP_PLUGIN_FILE, config);
        } catch (const std::exception& e) {
            return e.what();
        }
        return "accepted";
    };
    json config = demo_config();
    config["model"] = "/nonexistent/part.stl";
    EXPECT_NE(refused(config).find("/nonexistent/part.stl"), std::string::npos) << refused(config);
    config = demo_config();
    config["crop_min"] = {0, 0, 0};
    EXPECT_NE(refused(config).find("crop_min and crop_max go together"), std::string::npos) << refused(config);
    config["crop_max"] = {1, -1, 1};
    EXPECT_NE(refused(config).find("crop_max: must be above crop_min"), std::string::npos) << refused(config);
    config = demo_config();
    config["feature_radius_m"] = 0.02;
    EXPECT_NE(refused(config).find("feature_radius_m"), std::string::npos) << refused(config);
}
