// euclidean (thesis §4.2.2, DOMAIN §7): the distance from the current TCP to the candidate's TCP, divided by the
// weight; candidates farther than distance_threshold are discarded.
#include <grasp/sdk/scoring.hpp>

namespace {

class Euclidean final : public grasp::sdk::MetricScorer {
public:
    static constexpr grasp::sdk::Metadata metadata{
        "org.adaptive-grasp.scoring.euclidean", "euclidean", "Adaptive Grasp Planner", "1.1.0",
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

    Euclidean(const grasp::sdk::Host&, const nlohmann::json& json)
        : MetricScorer(grasp::sdk::checked_weight(grasp::sdk::Config(json)),
                       grasp::sdk::checked_threshold(grasp::sdk::Config(json), "distance_threshold"),
                       "farther from the TCP than distance_threshold") {}

private:
    double metric(const grasp_scoring_context& context, const Eigen::Isometry3d& candidate) const override {
        return (candidate.translation() - grasp::sdk::to_isometry(context.tcp_in_world).translation()).norm();
    }
};

}  // namespace

GRASP_EXPORT_PLUGINS(Euclidean)
