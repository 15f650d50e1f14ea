// object_registration (docs/domain.md §4, thesis §4.1.3.3): the object's pose from registering its model (a CAD mesh or
// a model cloud) against a scene cloud from a camera. The registration runs on a worker thread from the first readiness
// check or pose request (graspd checks readiness right after loading) and again whenever the scene changes, so that
// check_ready can say "registering" while the daemon waits and get_pose answers from the result without blocking the
// teaching loop.
#include "registration.hpp"

#include <grasp/geometry/pose_json.hpp>
#include <grasp/scene/scene_files.hpp>
#include <grasp/sdk/plugin.hpp>

#include <Eigen/Geometry>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

namespace {

namespace fs = std::filesystem;
using object_registration::Settings;

grasp::sdk::Error config_error(const std::string& message) {
    return grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, message);
}

double seconds_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string format(const char* pattern, double a, double b = 0, double c = 0, double d = 0) {
    char text[256];
    std::snprintf(text, sizeof text, pattern, a, b, c, d);
    return text;
}

Eigen::Vector3f vector3(const grasp::sdk::Config& config, const std::string& key) {
    const auto values = config.require<std::vector<double>>(key);
    if (values.size() != 3) throw config_error(key + ": expected [x, y, z]");
    return Eigen::Vector3d(values[0], values[1], values[2]).cast<float>();
}

Eigen::Isometry3d read_pose(const nlohmann::json& json, const std::string& key) {
    if (!json.contains(key)) return Eigen::Isometry3d::Identity();
    try {
        return grasp::geometry::pose_from_json(json.at(key), key).isometry();
    } catch (const std::invalid_argument& e) {
        throw config_error(e.what());
    }
}

// Where the scene cloud comes from. A file now (a capture script can rewrite it: a new modification time or size
// is a new scene); a camera driver is another source behind the same two calls.
class SceneFile {
public:
    explicit SceneFile(fs::path path) : path_(std::move(path)) {}

    // Empty when the scene cannot be had now, with the reason in `why`.
    std::string stamp(std::string& why) const {
        std::error_code error;
        const auto time = fs::last_write_time(path_, error);
        const auto size = error ? 0 : fs::file_size(path_, error);
        if (error) {
            why = "the scene file " + path_.string() + " cannot be read: " + error.message();
            return {};
        }
        return std::to_string(time.time_since_epoch().count()) + ":" + std::to_string(size);
    }

    std::vector<float> capture() const { return grasp::scene::read_point_cloud(path_).xyz; }

private:
    fs::path path_;
};

class ObjectRegistration final : public grasp::sdk::LocalisationPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.localisation.object-registration")
            .name("object_registration")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description(
                "The object's pose from registering its CAD model or model cloud against a scene point cloud (FPFH + "
                "RANSAC, then ICP), with a fitness threshold.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "model": {"type": "string", "description": "the object model: a mesh (PLY, STL, OBJ, sampled) or a cloud (PCD)",
              "examples": ["scenes/pcl_milk_clutter/milk.pcd"]},
    "model_kind": {"type": "string", "enum": ["auto", "mesh", "cloud"], "default": "auto",
                   "description": "auto: .pcd is a cloud, anything else a mesh; cloud reads a PLY as points"},
    "model_scale": {"type": "number", "exclusiveMinimum": 0, "default": 1.0,
                    "description": "to metres: 0.001 for millimetres, 0.0254 for inches"},
    "model_samples": {"type": "integer", "minimum": 1000, "maximum": 2000000, "default": 50000,
                      "description": "points sampled on a mesh model's surface"},
    "cloud_viewpoint": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
                        "default": [0, 0, 0], "description": "a model cloud's camera, in the model's frame (metres)"},
    "scene_source": {"type": "string", "enum": ["file"], "default": "file"},
    "scene_file": {"type": "string",
                   "description": "PCD or PLY in the camera's frame (the camera at its origin), registered anew when it changes",
                   "examples": ["scenes/pcl_milk_clutter/milk_cartoon_all_small_clorox.pcd"]},
    "camera_to_world": {"type": "object", "description": "the camera's pose in the world",
                        "properties": {"position": {"type": "array", "items": {"type": "number"}},
                                       "orientation": {"type": "array", "items": {"type": "number"}}},
                        "additionalProperties": false},
    "crop_min": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
                 "description": "with crop_max: keep only this box of the scene, in the camera's frame"},
    "crop_max": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
    "voxel_leaf_m": {"type": "number", "minimum": 0.002, "maximum": 0.05, "default": 0.01,
                     "description": "the coarse (feature) resolution"},
    "fine_leaf_m": {"type": "number", "minimum": 0.001, "maximum": 0.05, "default": 0.004,
                    "description": "the resolution of the final ICP and the fitness"},
    "remove_support_plane": {"type": "boolean", "default": true},
    "plane_distance_m": {"type": "number", "minimum": 0.001, "maximum": 0.1, "default": 0.01},
    "normal_radius_m": {"type": "number", "minimum": 0.004, "maximum": 0.2, "default": 0.03},
    "feature_radius_m": {"type": "number", "minimum": 0.005, "maximum": 0.3, "default": 0.05},
    "ransac_iterations": {"type": "integer", "minimum": 100, "maximum": 1000000, "default": 5000, "description": "per view"},
    "ransac_retry_iterations": {"type": "integer", "minimum": 0, "maximum": 1000000, "default": 20000,
                                "description": "per view, for a second search when the first found nothing above min_fitness (0: none)"},
    "ransac_similarity": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.9},
    "ransac_max_correspondence_m": {"type": "number", "minimum": 0.001, "maximum": 0.2, "default": 0.025},
    "ransac_inlier_fraction": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.25},
    "ransac_accept_fraction": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.6,
                               "description": "a pose explaining this share of the model ends the search early"},
    "icp_iterations": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 50},
    "icp_max_correspondence_m": {"type": "number", "minimum": 0.001, "maximum": 0.2, "default": 0.02},
    "fine_icp_max_correspondence_m": {"type": "number", "minimum": 0.001, "maximum": 0.2, "default": 0.008},
    "inlier_distance_m": {"type": "number", "minimum": 0.0005, "maximum": 0.1, "default": 0.006},
    "min_fitness": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.6,
                    "description": "below it the object is not found"},
    "seed": {"type": "integer", "minimum": 0, "maximum": 4294967295, "default": 1}
  },
  "required": ["model", "scene_file"],
  "additionalProperties": false
})schema");

    ObjectRegistration(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        settings_ = read_settings(config);
        min_fitness_ = config.require<double>("min_fitness");
        settings_.retry_below_fitness = min_fitness_;
        camera_to_world_ = read_pose(json, "camera_to_world");
        const std::string source = config.require<std::string>("scene_source");
        if (source != "file") throw config_error("scene_source: '" + source + "' is not a source (file)");
        scene_ = std::make_unique<SceneFile>(host.resolve_path(config.require<std::string>("scene_file")));
        model_ = load_model(host, config);
        worker_ = std::thread([this] { work(); });
    }

    ~ObjectRegistration() override {
        {
            std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        worker_.join();
    }

    void check_ready() override {
        std::unique_lock lock(mutex_);
        const std::string reason = readiness(lock);
        if (!reason.empty()) throw grasp::sdk::Error(GRASP_ERROR_NOT_READY, reason);
    }

    grasp_pose_result get_pose(const grasp_pose_request& request) override {
        const double deadline = seconds_now() + request.timeout_s;
        std::unique_lock lock(mutex_);
        std::string reason = readiness(lock);
        while (!reason.empty() && pending() && seconds_now() < deadline) {
            if (host_.cancelled()) throw grasp::sdk::Error(GRASP_ERROR_CANCELLED, "cancelled by the host");
            done_.wait_for(lock, std::chrono::milliseconds(50));
            reason = readiness(lock);
        }
        if (!reason.empty()) {
            throw grasp::sdk::Error(pending() ? GRASP_ERROR_TIMEOUT : GRASP_ERROR_NOT_READY, reason);
        }
        const Eigen::Isometry3d pose = camera_to_world_ * Eigen::Isometry3d(result_.model_to_scene.cast<double>());
        const Eigen::Quaterniond q(pose.rotation());
        grasp_pose_result out{};
        out.sample_count = 1;
        out.pose = {{pose.translation().x(), pose.translation().y(), pose.translation().z()},
                    {q.x(), q.y(), q.z(), q.w()}};
        out.quality = result_.fitness;
        out.timestamp_s = captured_at_;
        return out;
    }

private:
    static Settings read_settings(const grasp::sdk::Config& config) {
        Settings s;
        s.voxel_leaf_m = config.require<double>("voxel_leaf_m");
        s.fine_leaf_m = config.require<double>("fine_leaf_m");
        if (config.json().contains("crop_min") != config.json().contains("crop_max")) {
            throw config_error("crop_min: crop_min and crop_max go together");
        }
        if (config.json().contains("crop_min")) {
            s.crop = object_registration::CropBox{vector3(config, "crop_min"), vector3(config, "crop_max")};
            if ((s.crop->min.array() >= s.crop->max.array()).any()) {
                throw config_error("crop_max: must be above crop_min on every axis");
            }
        }
        s.remove_support_plane = config.require<bool>("remove_support_plane");
        s.plane_distance_m = config.require<double>("plane_distance_m");
        s.normal_radius_m = config.require<double>("normal_radius_m");
        s.feature_radius_m = config.require<double>("feature_radius_m");
        s.ransac_iterations = config.require<int>("ransac_iterations");
        s.ransac_retry_iterations = config.require<int>("ransac_retry_iterations");
        s.ransac_similarity = config.require<double>("ransac_similarity");
        s.ransac_max_correspondence_m = config.require<double>("ransac_max_correspondence_m");
        s.ransac_inlier_fraction = config.require<double>("ransac_inlier_fraction");
        s.ransac_accept_fraction = config.require<double>("ransac_accept_fraction");
        s.icp_iterations = config.require<int>("icp_iterations");
        s.icp_max_correspondence_m = config.require<double>("icp_max_correspondence_m");
        s.fine_icp_max_correspondence_m = config.require<double>("fine_icp_max_correspondence_m");
        s.inlier_distance_m = config.require<double>("inlier_distance_m");
        s.seed = static_cast<unsigned>(config.require<int64_t>("seed"));
        // The voxel grid indexes cells in 32 bits; a leaf far below the features' radii only wastes time.
        if (s.normal_radius_m < 2.0 * s.voxel_leaf_m)
            throw config_error("normal_radius_m: must be at least 2 voxel_leaf_m");
        if (s.feature_radius_m <= s.normal_radius_m)
            throw config_error("feature_radius_m: must exceed normal_radius_m");
        return s;
    }

    static object_registration::Model load_model(const grasp::sdk::Host& host, const grasp::sdk::Config& config) {
        const fs::path file = host.resolve_path(config.require<std::string>("model"));
        const double scale = config.require<double>("model_scale");
        std::string kind = config.require<std::string>("model_kind");
        const auto samples = config.require<int>("model_samples");
        if (samples < 1000) throw config_error("model_samples: must be at least 1000");
        const Eigen::Vector3f eye =
            config.json().contains("cloud_viewpoint") ? vector3(config, "cloud_viewpoint") : Eigen::Vector3f::Zero();
        if (kind == "auto") kind = file.extension() == ".pcd" ? "cloud" : "mesh";
        try {
            if (kind == "cloud") {
                std::vector<float> xyz = grasp::scene::read_point_cloud(file).xyz;
                for (float& v : xyz) v = static_cast<float>(v * scale);
                return object_registration::cloud_model(xyz, eye);
            }
            if (kind != "mesh") throw config_error("model_kind: '" + kind + "' is not auto, mesh or cloud");
            const grasp::scene::Mesh mesh = grasp::scene::read_mesh(file, scale);
            return object_registration::sample_mesh(mesh.vertices, mesh.triangles, static_cast<std::size_t>(samples),
                                                    static_cast<unsigned>(config.require<int64_t>("seed")));
        } catch (const grasp::sdk::Error&) {
            throw;
        } catch (const std::exception& e) {
            throw grasp::sdk::Error(GRASP_ERROR_IO, std::string("model: ") + e.what());
        }
    }

    // Empty when a pose can be answered. Starts a registration when the scene is new.
    std::string readiness(std::unique_lock<std::mutex>&) {
        std::string why;
        const std::string stamp = scene_->stamp(why);
        if (stamp.empty()) return why;
        if (stamp != registered_stamp_) {
            if (wanted_stamp_ != stamp) {
                wanted_stamp_ = stamp;
                wake_.notify_all();
            }
            return format("registering the model against the scene (%.1f s so far)",
                          registering_ ? seconds_now() - started_at_ : 0.0);
        }
        if (!failure_.empty()) return failure_;
        if (result_.fitness < min_fitness_) {
            return format(
                "object not found: the best registration explains %.0f%% of the visible model, "
                "min_fitness is %.0f%% (%.0f RANSAC iterations)",
                100.0 * result_.fitness, 100.0 * min_fitness_, result_.ransac_iterations);
        }
        return {};
    }

    // A registration is asked for or running (called under the lock).
    bool pending() const { return !wanted_stamp_.empty() && wanted_stamp_ != registered_stamp_; }

    void work() {
        std::unique_lock lock(mutex_);
        while (true) {
            wake_.wait(lock, [&] { return stopping_ || pending(); });
            if (stopping_) return;
            const std::string stamp = wanted_stamp_;
            registering_ = true;
            started_at_ = seconds_now();
            lock.unlock();
            object_registration::Result result;
            std::string failure;
            try {
                const std::vector<float> scene = scene_->capture();
                result =
                    object_registration::register_model(model_, scene, settings_, [this] { return stop_requested(); });
            } catch (const object_registration::Cancelled&) {
                return;
            } catch (const std::exception& e) {
                failure = std::string("object not found: ") + e.what();
            }
            log_result(result, failure);
            lock.lock();
            registering_ = false;
            registered_stamp_ = stamp;
            result_ = result;
            failure_ = failure;
            captured_at_ = started_at_;
            done_.notify_all();
        }
    }

    bool stop_requested() {
        std::lock_guard lock(mutex_);
        return stopping_;
    }

    void log_result(const object_registration::Result& r, const std::string& failure) const {
        if (!failure.empty()) {
            host_.warn(failure);
            return;
        }
        host_.info(format("registered: fitness %.2f (min_fitness %.2f), inlier RMSE %.1f mm, %.2f s", r.fitness,
                          min_fitness_, 1000.0 * r.rmse_m, r.seconds) +
                   (r.retried ? ", with a second, longer search" : ""));
    }

    grasp::sdk::Host host_;
    Settings settings_;
    double min_fitness_ = 0.6;
    Eigen::Isometry3d camera_to_world_ = Eigen::Isometry3d::Identity();
    std::unique_ptr<SceneFile> scene_;
    object_registration::Model model_;

    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    bool stopping_ = false;
    bool registering_ = false;
    std::string wanted_stamp_;
    std::string registered_stamp_;
    object_registration::Result result_;
    std::string failure_;
    double started_at_ = 0.0;
    double captured_at_ = 0.0;
    std::thread worker_;
};

}  // namespace

GRASP_EXPORT_PLUGINS(ObjectRegistration)
