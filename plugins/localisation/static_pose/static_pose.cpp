// static_pose (docs/domain.md §4): a fixed, configured pose, for objects held in fixtures and jigs whose pose is known.
#include <grasp/sdk/plugin.hpp>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>

namespace {

class StaticPose final : public grasp::sdk::LocalisationPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.localisation.static-pose")
            .name("static_pose")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description("A fixed pose from the configuration, for objects in fixtures or jigs.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "position": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
                 "default": [0, 0, 0], "description": "metres, in the world frame"},
    "orientation": {"type": "array", "items": {"type": "number"}, "minItems": 4, "maxItems": 4,
                    "default": [0, 0, 0, 1], "description": "quaternion x y z w (normalised on load)"},
    "quality": {"type": "number", "minimum": 0, "maximum": 1, "default": 1}
  },
  "additionalProperties": false
})schema");

    StaticPose(const grasp::sdk::Host&, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        const auto position = config.require<std::vector<double>>("position");
        const auto orientation = config.require<std::vector<double>>("orientation");
        quality_ = config.require<double>("quality");
        if (position.size() != 3) throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "position: expected [x, y, z]");
        if (orientation.size() != 4) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "orientation: expected [x, y, z, w]");
        }
        Eigen::Quaterniond q(orientation[3], orientation[0], orientation[1], orientation[2]);
        if (!q.coeffs().allFinite() || q.norm() == 0.0) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "orientation: must be a finite, non-zero quaternion");
        }
        if (!std::isfinite(position[0] + position[1] + position[2])) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "position: must be finite");
        }
        if (!(quality_ >= 0.0 && quality_ <= 1.0)) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "quality: must be in [0, 1]");
        }
        q.normalize();
        pose_ = {{position[0], position[1], position[2]}, {q.x(), q.y(), q.z(), q.w()}};
    }

    void check_ready() override {}

    grasp_pose_result get_pose(const grasp_pose_request&) override {
        grasp_pose_result result{};
        result.sample_count = 1;
        result.pose = pose_;
        result.quality = quality_;
        result.timestamp_s = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        return result;
    }

private:
    grasp_pose pose_{};
    double quality_ = 1.0;
};

}  // namespace

GRASP_EXPORT_PLUGINS(StaticPose)
