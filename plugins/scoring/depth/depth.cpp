// depth (thesis §4.2.1, docs/domain.md §7): |z| of the candidate's position in the current TCP frame (how far the
// gripper must travel along its approach axis), divided by the weight; deeper than distance_threshold is discarded.
#include <grasp/sdk/scoring.hpp>

namespace {

class Depth final : public grasp::sdk::MetricScorer {
public:
    static constexpr auto metadata = grasp::sdk::Metadata()
                                         .id("org.adaptive-grasp.scoring.depth")
                                         .name("depth")
                                         .vendor("Adaptive Grasp Planner")
                                         .version("1.0.0")
                                         .description(
                                             "Depth of the candidate along the current TCP's z axis, divided by the "
                                             "weight; deep candidates are discarded.")
                                         .license("Apache-2.0")
                                         .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC)
                                         .config_schema(grasp::sdk::distance_metric_schema);

    Depth(const grasp::sdk::Host&, const nlohmann::json& json) :
        MetricScorer(json, "deeper along the TCP's z axis than distance_threshold") {}

private:
    double metric(const grasp_scoring_context& context, const Eigen::Isometry3d& candidate) const override {
        return std::abs((grasp::sdk::to_isometry(context.tcp_in_world).inverse() * candidate.translation()).z());
    }
};

}  // namespace

GRASP_EXPORT_PLUGINS(Depth)
