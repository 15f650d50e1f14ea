// Writes one cost and one verdict past the end of the host's output arrays.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("writes-past-output");
    void score(const grasp_scoring_context& context, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        MinimalScorer::score(context, candidates, output);
        output.costs[candidates.size()] = 2.0;
        output.verdicts[candidates.size()] = GRASP_VERDICT_KEEP;
    }
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
