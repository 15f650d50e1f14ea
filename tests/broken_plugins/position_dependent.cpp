// Costs a candidate by its place in the batch, so reordering a dataset changes the chosen grasp.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("position-dependent");
    void score(const grasp_scoring_context&, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            output.costs[i] = static_cast<double>(i);
            output.verdicts[i] = GRASP_VERDICT_KEEP;
        }
    }
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
