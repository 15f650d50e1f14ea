// roll, pitch and yaw (thesis §4.2.5–4.2.7, docs/domain.md §7): one ZYX angle, in degrees, of the rotation from the
// current TCP to the candidate (R = R_tcp⁻¹ · R_candidate, both in the world). Cost |angle| / weight; an angle outside
// [min_angle_threshold, max_angle_threshold] is discarded.
#include <grasp/geometry/pose.hpp>
#include <grasp/sdk/scoring.hpp>

namespace {

using grasp::sdk::Error;

enum class Axis { roll, pitch, yaw };

constexpr int32_t below_minimum = 16;
constexpr int32_t above_maximum = 17;

constexpr const char schema[] = R"schema({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1, "default": 1,
               "description": "importance is inversely proportional to the weight (cost = |angle in degrees| / weight)"},
    "min_angle_threshold": {"type": "number", "minimum": -180, "maximum": 180, "default": -180,
                            "description": "degrees; candidates with a smaller angle are discarded"},
    "max_angle_threshold": {"type": "number", "minimum": -180, "maximum": 180, "default": 180,
                            "description": "degrees; candidates with a larger angle are discarded"}
  },
  "additionalProperties": false
})schema";

template <Axis axis>
class TcpAngle : public grasp::sdk::ScoringPlugin {
public:
    TcpAngle(const grasp::sdk::Host&, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        weight_ = grasp::sdk::checked_weight(config);
        min_ = config.get<double>("min_angle_threshold", -180.0);
        max_ = config.get<double>("max_angle_threshold", 180.0);
        if (!(min_ <= max_))
            throw Error(GRASP_ERROR_INVALID_CONFIG, "min_angle_threshold: must not exceed max_angle_threshold");
    }

    void score(const grasp_scoring_context& context, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        const Eigen::Quaterniond tcp(grasp::sdk::to_isometry(context.tcp_in_world).linear());
        grasp::sdk::score_in_world(
            context, candidates, output, [&](std::size_t i, const Eigen::Isometry3d& pose) -> int32_t {
                const auto angles = grasp::geometry::to_zyx(tcp.conjugate() * Eigen::Quaterniond(pose.linear()));
                const double radians = axis == Axis::roll    ? angles.roll
                                       : axis == Axis::pitch ? angles.pitch
                                                             : angles.yaw;
                const double degrees = grasp::geometry::radians_to_degrees(radians);
                output.costs[i] = std::abs(degrees) / weight_;
                return degrees < min_ ? below_minimum : degrees > max_ ? above_maximum : GRASP_VERDICT_KEEP;
            });
    }

    const char* describe_verdict(int32_t verdict) const override {
        switch (verdict) {
        case below_minimum:
            return "angle below min_angle_threshold";
        case above_maximum:
            return "angle above max_angle_threshold";
        default:
            return grasp::sdk::describe_common_verdict(verdict);
        }
    }

private:
    double weight_ = 1.0, min_ = -180.0, max_ = 180.0;
};

class Roll final : public TcpAngle<Axis::roll> {
public:
    using TcpAngle::TcpAngle;
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.scoring.roll")
            .name("roll")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description("Roll (about x, ZYX) from the current TCP to the candidate; outside [min, max] is discarded.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC)
            .config_schema(schema);
};

class Pitch final : public TcpAngle<Axis::pitch> {
public:
    using TcpAngle::TcpAngle;
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.scoring.pitch")
            .name("pitch")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description("Pitch (about y, ZYX) from the current TCP to the candidate; outside [min, max] is discarded.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC)
            .config_schema(schema);
};

class Yaw final : public TcpAngle<Axis::yaw> {
public:
    using TcpAngle::TcpAngle;
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.scoring.yaw")
            .name("yaw")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description("Yaw (about z, ZYX) from the current TCP to the candidate; outside [min, max] is discarded.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC)
            .config_schema(schema);
};

}  // namespace

GRASP_EXPORT_PLUGINS(Roll, Pitch, Yaw)
