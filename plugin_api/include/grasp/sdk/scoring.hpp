// Helpers for scoring plugins (C++17, Eigen): poses of the request's frames and candidates, and the parameter
// checks every heuristic shares. Header-only, like the rest of the SDK.
#pragma once

#include <grasp/plugin_api/scoring.h>
#include <grasp/sdk/plugin.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace grasp::sdk {

inline Eigen::Isometry3d to_isometry(const grasp_pose& pose) {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.linear() =
        Eigen::Quaterniond(pose.orientation[3], pose.orientation[0], pose.orientation[1], pose.orientation[2])
            .normalized()
            .toRotationMatrix();
    transform.translation() = Eigen::Vector3d(pose.position[0], pose.position[1], pose.position[2]);
    return transform;
}

// The pose of `frame` in the world: "" and "world" are the world, "object" and "tcp" the request's poses, anything
// else one of the request's named frames (whose parents are resolved in turn). None when the request lacks it.
inline std::optional<Eigen::Isometry3d> frame_in_world(const grasp_scoring_context& context, std::string_view frame,
                                                       int depth = 0) {
    if (frame.empty() || frame == "world") return Eigen::Isometry3d::Identity();
    if (frame == "object") return to_isometry(context.object_in_world);
    if (frame == "tcp") return to_isometry(context.tcp_in_world);
    if (depth > 32 || context.frames == nullptr) return std::nullopt;  // a cycle, or no frames at all
    for (uint64_t i = 0; i < context.frame_count; ++i) {
        const grasp_named_pose& named = context.frames[i];
        if (named.frame_id == nullptr || frame != named.frame_id) continue;
        const auto parent = frame_in_world(context, named.parent_frame_id ? named.parent_frame_id : "", depth + 1);
        if (!parent) return std::nullopt;
        return *parent * to_isometry(named.pose);
    }
    return std::nullopt;
}

// A candidate's TCP pose in the world (its parent frame is the object's when empty).
inline std::optional<Eigen::Isometry3d> candidate_in_world(const grasp_scoring_context& context,
                                                           const grasp_candidate& candidate) {
    const char* parent = candidate.parent_frame_id;
    if (parent == nullptr || parent[0] == '\0')
        return to_isometry(context.object_in_world) * to_isometry(candidate.pose);
    const auto frame = frame_in_world(context, parent);
    if (!frame) return std::nullopt;
    return *frame * to_isometry(candidate.pose);
}

// The pre-grasp pose: `offset` metres back along the candidate's approach axis (TCP +z points at the object).
inline Eigen::Isometry3d approach_of(const Eigen::Isometry3d& grasp, double offset) {
    Eigen::Isometry3d approach = grasp;
    approach.translation() -= offset * grasp.linear().col(2);
    return approach;
}

// The parameters every heuristic of the thesis has: a weight >= 1 (cost = metric / weight).
inline double checked_weight(const Config& config) {
    const double weight = config.get<double>("weight", 1.0);
    if (!(weight >= 1.0) || !std::isfinite(weight))
        throw Error(GRASP_ERROR_INVALID_CONFIG, "weight: must be at least 1");
    return weight;
}

// A distance threshold: 0 (the default) disables it.
inline double checked_threshold(const Config& config, const std::string& key) {
    const double threshold = config.get<double>(key, 0.0);
    if (!(threshold >= 0.0) || !std::isfinite(threshold)) {
        throw Error(GRASP_ERROR_INVALID_CONFIG, key + ": must be 0 (off) or positive");
    }
    return threshold;
}

// Discard reasons shared by the built-in heuristics (each adds its own from 16 up).
enum CommonVerdict : int32_t {
    verdict_unknown_frame = 1,  // the candidate's parent frame (or a frame the heuristic needs) is not in the request
    verdict_non_finite = 2,
};

inline const char* describe_common_verdict(int32_t verdict) {
    switch (verdict) {
    case verdict_unknown_frame:
        return "a frame it needs is not known to the request";
    case verdict_non_finite:
        return "non-finite pose";
    default:
        return nullptr;
    }
}

// The loop every heuristic has: for each candidate whose world pose is known and finite, `evaluate(i, pose)`
// returns its verdict (and may set output.costs[i], 0 otherwise); the others get verdict_unknown_frame or
// verdict_non_finite.
template <class Evaluate>
void score_in_world(const grasp_scoring_context& context, const Candidates& candidates, grasp_scoring_output& output,
                    Evaluate&& evaluate) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        output.costs[i] = 0.0;
        const auto pose = candidate_in_world(context, candidates[i]);
        if (!pose) {
            output.verdicts[i] = verdict_unknown_frame;
        } else if (!pose->matrix().allFinite()) {
            output.verdicts[i] = verdict_non_finite;
        } else {
            output.verdicts[i] = evaluate(i, *pose);
        }
    }
}

// The configuration schema of a MetricScorer whose metric is a distance.
inline constexpr const char distance_metric_schema[] = R"schema({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1, "default": 1,
               "description": "importance is inversely proportional to the weight (cost = metric / weight)"},
    "distance_threshold": {"type": "number", "minimum": 0, "default": 0,
                           "description": "metres; candidates whose metric is larger are discarded; 0 disables the threshold"}
  },
  "additionalProperties": false
})schema";

// The shape of most of the thesis' heuristics: a metric per candidate, cost = metric / weight, and candidates whose
// metric is above a threshold (0: none) discarded. Subclasses compute the metric from the candidate's world pose.
class MetricScorer : public ScoringPlugin {
public:
    static constexpr int32_t verdict_above_threshold = 16;

    MetricScorer(double weight, double threshold, const char* threshold_reason) :
        weight_(weight), threshold_(threshold), threshold_reason_(threshold_reason) {}
    // `weight` and `distance_threshold` from a configuration of distance_metric_schema.
    MetricScorer(const nlohmann::json& config, const char* threshold_reason) :
        MetricScorer(checked_weight(Config(config)), checked_threshold(Config(config), "distance_threshold"),
                     threshold_reason) {}

    void score(const grasp_scoring_context& context, const Candidates& candidates,
               grasp_scoring_output& output) override {
        score_in_world(context, candidates, output, [&](std::size_t i, const Eigen::Isometry3d& pose) -> int32_t {
            const double value = metric(context, pose);
            if (!std::isfinite(value)) return verdict_non_finite;
            output.costs[i] = value / weight_;
            return threshold_ > 0.0 && value > threshold_ ? verdict_above_threshold : GRASP_VERDICT_KEEP;
        });
    }

    const char* describe_verdict(int32_t verdict) const override {
        return verdict == verdict_above_threshold ? threshold_reason_ : describe_common_verdict(verdict);
    }

protected:
    // The metric (not negative) for a candidate at `candidate` (its TCP pose in the world).
    virtual double metric(const grasp_scoring_context& context, const Eigen::Isometry3d& candidate) const = 0;

private:
    double weight_;
    double threshold_;
    const char* threshold_reason_;
};

}  // namespace grasp::sdk
