// depth (thesis §4.2.1, DOMAIN §7): |z| of the candidate's position in the current TCP frame (how far the gripper
// must travel along its approach axis), divided by the weight; deeper than distance_threshold is discarded.
#include <grasp/sdk/scoring.hpp>

namespace {

class Depth final : public grasp::sdk::MetricScorer {
public:
    static constexpr grasp::sdk::Metadata metadata{
        "org.adaptive-grasp.scoring.depth", "depth", "Adaptive Grasp Planner", "1.0.0",
        "Depth of the candidate along the current TCP's z axis, divided by the weight; deep candidates are discarded.",
        "Apache-2.0", "", GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC,
        R"schema({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1, "default": 1,
               "description": "importance is inversely proportional to the weight (cost = depth / weight)"},
    "distance_threshold": {"type": "number", "minimum": 0, "default": 0,
                           "description": "metres; candidates deeper than this are discarded; 0 disables the threshold"}
  },
  "additionalProperties": false
})schema"};

    Depth(const grasp::sdk::Host&, const nlohmann::json& json)
        : MetricScorer(grasp::sdk::checked_weight(grasp::sdk::Config(json)),
                       grasp::sdk::checked_threshold(grasp::sdk::Config(json), "distance_threshold"),
                       "deeper along the TCP's z axis than distance_threshold") {}

private:
    double metric(const grasp_scoring_context& context, const Eigen::Isometry3d& candidate) const override {
        return std::abs((grasp::sdk::to_isometry(context.tcp_in_world).inverse() * candidate.translation()).z());
    }
};

}  // namespace

GRASP_EXPORT_PLUGINS(Depth)
