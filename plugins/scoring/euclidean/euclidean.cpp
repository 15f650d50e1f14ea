// euclidean (thesis §4.2, DOMAIN §7): the distance from the current TCP to the candidate's TCP pose in the world,
// divided by the weight; candidates farther than distance_threshold are discarded.
#include <grasp/sdk/plugin.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>

namespace {

constexpr int32_t too_far = 1;
constexpr int32_t unknown_parent_frame = 2;
constexpr int32_t non_finite_pose = 3;

Eigen::Vector3d position_of(const grasp_pose& pose) { return {pose.position[0], pose.position[1], pose.position[2]}; }
Eigen::Quaterniond orientation_of(const grasp_pose& pose) {
    return {pose.orientation[3], pose.orientation[0], pose.orientation[1], pose.orientation[2]};
}

class Euclidean final : public grasp::sdk::ScoringPlugin {
public:
    static constexpr grasp::sdk::Metadata metadata{
        "org.adaptive-grasp.scoring.euclidean", "euclidean", "Adaptive Grasp Planner", "1.0.0",
        "Distance from the current TCP to the candidate, divided by the weight; far candidates are discarded.",
        "Apache-2.0", "", GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC,
        R"schema({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1, "default": 1,
               "description": "importance is inversely proportional to the weight (cost = distance / weight)"},
    "distance_threshold": {"type": "number", "minimum": 0, "default": 0,
                           "description": "metres; candidates farther away are discarded; 0 disables the threshold"}
  },
  "additionalProperties": false
})schema"};

    Euclidean(const grasp::sdk::Host&, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        weight_ = config.get<double>("weight", 1.0);
        threshold_ = config.get<double>("distance_threshold", 0.0);
        if (!(weight_ >= 1.0)) throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "weight: must be at least 1");
        if (!(threshold_ >= 0.0)) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "distance_threshold: must be 0 (off) or positive");
        }
    }

    void score(const grasp_scoring_context& context, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        const Eigen::Vector3d tcp = position_of(context.tcp_in_world);
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            output.costs[i] = 0.0;
            Eigen::Vector3d world;
            if (!world_position(context, candidates[i], world)) {
                output.verdicts[i] = unknown_parent_frame;
                continue;
            }
            if (!world.allFinite()) {
                output.verdicts[i] = non_finite_pose;
                continue;
            }
            const double distance = (world - tcp).norm();
            output.costs[i] = distance / weight_;
            output.verdicts[i] = threshold_ > 0.0 && distance > threshold_ ? too_far : GRASP_VERDICT_KEEP;
        }
    }

    const char* describe_verdict(int32_t verdict) const override {
        switch (verdict) {
        case too_far: return "farther from the TCP than distance_threshold";
        case unknown_parent_frame: return "parent frame not known to the request";
        case non_finite_pose: return "non-finite pose";
        default: return nullptr;
        }
    }

private:
    // The candidate's position in the world: via the object pose, or via the named frame it is given in.
    static bool world_position(const grasp_scoring_context& context, const grasp_candidate& candidate,
                               Eigen::Vector3d& world) {
        const grasp_pose* parent = &context.object_in_world;
        if (candidate.parent_frame_id != nullptr && candidate.parent_frame_id[0] != '\0' &&
            std::strcmp(candidate.parent_frame_id, "object") != 0) {
            parent = nullptr;
            if (std::strcmp(candidate.parent_frame_id, "world") == 0) {
                world = position_of(candidate.pose);
                return true;
            }
            for (uint64_t f = 0; f < context.frame_count; ++f) {
                if (std::strcmp(context.frames[f].frame_id, candidate.parent_frame_id) == 0) parent = &context.frames[f].pose;
            }
            if (parent == nullptr) return false;
        }
        world = position_of(*parent) + orientation_of(*parent).normalized() * position_of(candidate.pose);
        return true;
    }

    double weight_ = 1.0;
    double threshold_ = 0.0;
};

}  // namespace

GRASP_EXPORT_PLUGINS(Euclidean)
