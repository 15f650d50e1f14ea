// stereo_tracker_tcp (docs/domain.md §4, thesis §4.1.3.3): the handler tool's pose from a stereo tracking server over
// TCP (docs/protocol/stereo-tracker.md). The server sends every sample of the acquisition window; this plugin averages
// them (positions, and rotations by Markley's method), refuses a window in which the tool moved, and applies the
// calibrated marker-to-TCP transform, so the pose it answers is the gripper's TCP in the world.
#include "tracker_client.hpp"

#include <grasp/geometry/pose_average.hpp>
#include <grasp/geometry/pose_json.hpp>
#include <grasp/sdk/plugin.hpp>

#include <cstdio>
#include <memory>

namespace {

using grasp::geometry::Pose;
using stereo_tracker::RequestError;

grasp::sdk::Error config_error(const std::string& message) {
    return grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, message);
}

Pose read_pose(const nlohmann::json& json, const std::string& key) {
    if (!json.contains(key)) return Pose::identity();
    try {
        return grasp::geometry::pose_from_json(json.at(key), key);
    } catch (const std::invalid_argument& e) {
        throw config_error(e.what());
    }
}

std::string format(const char* pattern, double a, double b, double c, double d, double e) {
    char text[256];
    std::snprintf(text, sizeof text, pattern, a, b, c, d, e);
    return text;
}

class StereoTrackerTcp final : public grasp::sdk::LocalisationPlugin {
public:
    static constexpr auto metadata = grasp::sdk::Metadata()
                                         .id("org.adaptive-grasp.localisation.stereo-tracker-tcp")
                                         .name("stereo_tracker_tcp")
                                         .vendor("Adaptive Grasp Planner")
                                         .version("1.0.0")
                                         .description(
                                             "The handler tool's TCP pose from a stereo tracking server over TCP, "
                                             "averaged over the acquisition window.")
                                         .license("Apache-2.0")
                                         .flags(GRASP_FLAG_THREAD_SAFE)
                                         .config_schema(R"schema({
  "type": "object",
  "properties": {
    "host": {"type": "string", "default": "127.0.0.1", "description": "the tracking server"},
    "port": {"type": "integer", "minimum": 1, "maximum": 65535, "default": 7020},
    "marker": {"type": "string", "default": "tool", "description": "the marker on the handler tool"},
    "heartbeat_timeout_s": {"type": "number", "exclusiveMinimum": 0, "maximum": 60, "default": 1.0,
                            "description": "no heartbeat for this long: the link is lost and reconnected"},
    "reconnect_min_s": {"type": "number", "exclusiveMinimum": 0, "maximum": 60, "default": 0.1},
    "reconnect_max_s": {"type": "number", "exclusiveMinimum": 0, "maximum": 60, "default": 2.0},
    "max_translation_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 0.002,
                          "description": "a sample farther than this from the window's mean: the tool moved"},
    "max_rotation_deg": {"type": "number", "exclusiveMinimum": 0, "maximum": 180, "default": 1.0},
    "min_quality": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.5},
    "min_samples": {"type": "integer", "minimum": 1, "default": 1},
    "marker_to_tcp": {"type": "object", "description": "the calibrated pose of the TCP in the marker's frame",
                      "properties": {"position": {"type": "array", "items": {"type": "number"}},
                                     "orientation": {"type": "array", "items": {"type": "number"}}},
                      "additionalProperties": false}
  },
  "additionalProperties": false
})schema");

    StereoTrackerTcp(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        stereo_tracker::Settings settings;
        settings.host = config.require<std::string>("host");
        const int port = config.require<int>("port");
        if (port < 1 || port > 65535) throw config_error("port: must be in 1..65535, not " + std::to_string(port));
        settings.port = static_cast<unsigned short>(port);
        settings.heartbeat_timeout_s = config.require<double>("heartbeat_timeout_s");
        settings.reconnect_min_s = config.require<double>("reconnect_min_s");
        settings.reconnect_max_s = config.require<double>("reconnect_max_s");
        if (settings.reconnect_max_s < settings.reconnect_min_s) {
            throw config_error("reconnect_max_s: must be at least reconnect_min_s");
        }
        marker_ = config.require<std::string>("marker");
        max_translation_ = config.require<double>("max_translation_m");
        max_rotation_deg_ = config.require<double>("max_rotation_deg");
        min_quality_ = config.require<double>("min_quality");
        min_samples_ = static_cast<std::size_t>(config.require<int>("min_samples"));
        marker_to_tcp_ = read_pose(json, "marker_to_tcp");
        client_ = std::make_unique<stereo_tracker::TrackerClient>(settings);
    }

    void check_ready() override {
        if (auto reason = client_->not_ready_reason()) throw grasp::sdk::Error(GRASP_ERROR_NOT_READY, *reason);
    }

    grasp_pose_result get_pose(const grasp_pose_request& request) override {
        const double timeout = request.timeout_s > 0 ? request.timeout_s : request.acquisition_window_s + 2.0;
        auto answer =
            client_->request(marker_, request.acquisition_window_s, timeout, [this] { return host_.cancelled(); });
        if (auto* failure = std::get_if<RequestError>(&answer)) {
            switch (failure->kind) {
            case RequestError::Kind::not_connected:
                throw grasp::sdk::Error(GRASP_ERROR_NOT_READY, failure->message);
            case RequestError::Kind::refused:
                throw grasp::sdk::Error(GRASP_ERROR_NOT_READY, failure->message);
            case RequestError::Kind::timeout:
                throw grasp::sdk::Error(GRASP_ERROR_TIMEOUT, failure->message);
            case RequestError::Kind::cancelled:
                throw grasp::sdk::Error(GRASP_ERROR_CANCELLED, failure->message);
            }
        }
        const auto& reply = std::get<grasp::tracker::PoseReply>(answer);
        std::vector<Pose> poses;
        double quality = 0.0, first = 0.0, last = 0.0;
        for (const auto& s : reply.samples) {
            if (s.quality < min_quality_) continue;
            if (poses.empty()) first = s.time_s;
            last = s.time_s;
            poses.push_back(s.pose);
            quality += s.quality;
        }
        if (poses.size() < min_samples_) {
            throw grasp::sdk::Error(GRASP_ERROR_NOT_READY,
                                    std::to_string(poses.size()) + " of " + std::to_string(reply.samples.size()) +
                                        " samples of marker '" + marker_ + "' had quality ≥ " +
                                        std::to_string(min_quality_).substr(0, 4) + "; at least " +
                                        std::to_string(min_samples_) + " are needed");
        }
        const auto average = grasp::geometry::average_poses(poses);
        const double rotation_deg = grasp::geometry::radians_to_degrees(average.max_rotation);
        if (average.max_translation > max_translation_ || rotation_deg > max_rotation_deg_) {
            throw grasp::sdk::Error(
                GRASP_ERROR_MOVING,
                format("the tool moved %.1f mm and %.2f° during the %.1f s window (limits %.1f mm, %.2f°)",
                       average.max_translation * 1000.0, rotation_deg, request.acquisition_window_s,
                       max_translation_ * 1000.0, max_rotation_deg_));
        }
        grasp_pose_result result{};
        result.sample_count = static_cast<uint32_t>(poses.size());
        result.pose = grasp::geometry::to_abi(average.mean * marker_to_tcp_);
        result.quality = quality / static_cast<double>(poses.size());
        result.timestamp_s = (first + last) / 2.0;
        return result;
    }

private:
    const grasp::sdk::Host& host_;
    std::string marker_;
    double max_translation_ = 0.002, max_rotation_deg_ = 1.0, min_quality_ = 0.5;
    std::size_t min_samples_ = 1;
    Pose marker_to_tcp_;
    std::unique_ptr<stereo_tracker::TrackerClient> client_;
};

}  // namespace

GRASP_EXPORT_PLUGINS(StereoTrackerTcp)
