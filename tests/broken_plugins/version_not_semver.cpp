// Gives its version as "1.0": not semantic versioning, so a host cannot compare it with another.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("version-not-semver").version("1.0");
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
