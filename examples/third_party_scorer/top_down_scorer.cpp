// top_down: prefers candidates that approach from above. Cost = the angle in degrees between the candidate's
// approach axis (TCP z, in the world) and the world's -z, divided by the weight; steeper than max_angle is
// discarded. Uses only the SDK: no Eigen, no grasp core.
#include <grasp/sdk/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {

struct Quaternion {
    double x, y, z, w;
};

Quaternion multiply(const Quaternion& a, const Quaternion& b) {
    return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

Quaternion orientation(const grasp_pose& pose) {
    return {pose.orientation[0], pose.orientation[1], pose.orientation[2], pose.orientation[3]};
}

class TopDown final : public grasp::sdk::ScoringPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("com.example.scoring.top-down")
            .name("top_down")
            .vendor("Example Integrator Ltd")
            .version("1.0.0")
            .description("Prefers candidates approaching from above; discards those steeper than max_angle.")
            .license("MIT")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1, "default": 1},
    "max_angle": {"type": "number", "minimum": 0, "maximum": 180, "default": 180,
                  "description": "degrees from straight down beyond which a candidate is discarded"}
  },
  "additionalProperties": false
})schema");

    TopDown(const grasp::sdk::Host&, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        weight_ = config.get<double>("weight", 1.0);
        max_angle_ = config.get<double>("max_angle", 180.0);
        if (!(weight_ >= 1.0)) throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "weight: must be at least 1");
        if (!(max_angle_ >= 0.0 && max_angle_ <= 180.0)) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "max_angle: must be in [0, 180]");
        }
    }

    void score(const grasp_scoring_context& context, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        const Quaternion object = orientation(context.object_in_world);
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            const Quaternion world = multiply(object, orientation(candidates[i].pose));
            const double norm2 = world.x * world.x + world.y * world.y + world.z * world.z + world.w * world.w;
            if (!std::isfinite(norm2) || norm2 == 0.0) {
                output.costs[i] = 0.0;
                output.verdicts[i] = 2;
                continue;
            }
            // World z of the approach axis: the (2, 2) entry of the rotation matrix, for any non-zero quaternion.
            const double approach_z =
                (world.w * world.w + world.z * world.z - world.x * world.x - world.y * world.y) / norm2;
            const double cosine = -approach_z;
            const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
            output.costs[i] = angle / weight_;
            output.verdicts[i] = angle > max_angle_ ? 1 : GRASP_VERDICT_KEEP;
        }
    }

    const char* describe_verdict(int32_t verdict) const override {
        return verdict == 1 ? "approach steeper than max_angle" : verdict == 2 ? "non-finite orientation" : nullptr;
    }

private:
    double weight_ = 1.0;
    double max_angle_ = 180.0;
};

}  // namespace

GRASP_EXPORT_PLUGINS(TopDown)
