// euclidean (thesis §4.2.2, docs/domain.md §7): the distance from the current TCP to the candidate's TCP, divided by
// the weight; candidates farther than distance_threshold are discarded.
#include <grasp/sdk/scoring.hpp>

namespace {

class Euclidean final : public grasp::sdk::MetricScorer {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.scoring.euclidean")
            .name("euclidean")
            .vendor("Adaptive Grasp Planner")
            .version("1.1.0")
            .description(
                "Distance from the current TCP to the candidate, divided by the weight; far candidates are discarded.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC)
            .config_schema(grasp::sdk::distance_metric_schema);

    Euclidean(const grasp::sdk::Host&, const nlohmann::json& json) :
        MetricScorer(json, "farther from the TCP than distance_threshold") {}

private:
    double metric(const grasp_scoring_context& context, const Eigen::Isometry3d& candidate) const override {
        return (candidate.translation() - grasp::sdk::to_isometry(context.tcp_in_world).translation()).norm();
    }
};

}  // namespace

GRASP_EXPORT_PLUGINS(Euclidean)
