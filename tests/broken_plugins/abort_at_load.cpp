// Aborts in a static constructor, i.e. inside dlopen.
#include "minimal_scorer.hpp"

#include <cstdlib>

namespace {
struct AbortOnLoad {
    AbortOnLoad() { std::abort(); }
} abort_on_load;

class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("abort-at-load");
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
