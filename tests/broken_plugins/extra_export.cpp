// Works, but exports a second symbol next to the entry.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("extra-export");
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)

extern "C" __attribute__((visibility("default"))) int grasp_test_exported_helper(void) { return 7; }
