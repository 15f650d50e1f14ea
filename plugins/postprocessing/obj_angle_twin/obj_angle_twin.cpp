// OBJ_ANGLE_TWIN (thesis §4.1.4.4, Snippet 4.8, Eq. 4.1; docs/domain.md §6): replicas of every candidate turned about
// the object frame's origin. The turn is T = Rz(azimuth) · Rx(polar), right-handed for positive angles (Eq. 4.1 as
// printed is Rz(-azimuth) · Rx(-polar)), applied as pose' = T · pose. With `replicas: n` the replicas are T^1 ...
// T^(n-1), e.g. azimuth 360/n for a part with n-fold symmetry. Replicas follow all originals: first every T^1 in the
// originals' order, then every T^2, and so on.
#include <grasp/geometry/pose.hpp>
#include <grasp/sdk/plugin.hpp>

#include <cmath>
#include <cstring>

namespace {

class ObjAngleTwin final : public grasp::sdk::PostprocessingPlugin {
public:
    static constexpr auto metadata = grasp::sdk::Metadata()
                                         .id("org.adaptive-grasp.postprocessing.obj-angle-twin")
                                         .name("OBJ_ANGLE_TWIN")
                                         .vendor("Adaptive Grasp Planner")
                                         .version("1.0.0")
                                         .description(
                                             "Adds replicas of every candidate turned about the object frame by "
                                             "azimuth (about z) and polar (about x).")
                                         .license("Apache-2.0")
                                         .flags(GRASP_FLAG_DETERMINISTIC)
                                         .config_schema(R"schema({
  "type": "object",
  "properties": {
    "azimuth": {"type": "number", "default": 30, "description": "degrees about the object's +z (counter-clockwise)"},
    "polar": {"type": "number", "default": 0, "description": "degrees about the object's +x, applied first"},
    "replicas": {"type": "integer", "minimum": 2, "maximum": 3600, "default": 2,
                 "description": "n: the original and n - 1 replicas at multiples of the turn"}
  },
  "additionalProperties": false
})schema");

    ObjAngleTwin(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        const double azimuth = config.require<double>("azimuth");
        const double polar = config.require<double>("polar");
        replicas_ = config.require<long long>("replicas");
        if (!std::isfinite(azimuth) || !std::isfinite(polar)) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "azimuth and polar must be finite");
        }
        if (replicas_ < 2 || replicas_ > 3600) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "replicas: must be in [2, 3600]");
        }
        turn_ = Eigen::Quaterniond(
            Eigen::AngleAxisd(grasp::geometry::degrees_to_radians(azimuth), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(grasp::geometry::degrees_to_radians(polar), Eigen::Vector3d::UnitX()));
    }

    void process(const grasp_dataset_view& input, const grasp::sdk::CandidateSink& output) override {
        const grasp::sdk::Candidates candidates(input.candidates);
        for (std::size_t i = 0; i < candidates.size(); ++i) output.emit(candidates[i], static_cast<int64_t>(i));
        std::size_t skipped = 0;
        Eigen::Quaterniond power = Eigen::Quaterniond::Identity();
        for (long long k = 1; k < replicas_; ++k) {
            host_.throw_if_cancelled();
            power = (turn_ * power).normalized();
            for (std::size_t i = 0; i < candidates.size(); ++i) {
                const grasp_candidate& original = candidates[i];
                if (!in_object_frame(original)) {
                    skipped += k == 1;
                    continue;
                }
                grasp::geometry::Pose pose = grasp::geometry::from_abi(original.pose);
                pose = grasp::geometry::Pose{power * pose.position, (power * pose.orientation).normalized()};
                grasp_candidate twin = original;
                twin.struct_size = sizeof(grasp_candidate);
                twin.id = nullptr;
                twin.pose = grasp::geometry::to_abi(pose);
                output.emit(twin, static_cast<int64_t>(i), "object angle twin");
            }
        }
        if (skipped > 0) {
            host_.warn(std::to_string(skipped) + " candidates are not in the object frame and were not replicated");
        }
    }

private:
    static bool in_object_frame(const grasp_candidate& candidate) {
        return candidate.parent_frame_id == nullptr || candidate.parent_frame_id[0] == '\0' ||
               std::strcmp(candidate.parent_frame_id, "object") == 0;
    }

    grasp::sdk::Host host_;
    Eigen::Quaterniond turn_ = Eigen::Quaterniond::Identity();
    long long replicas_ = 2;
};

}  // namespace

GRASP_EXPORT_PLUGINS(ObjAngleTwin)
