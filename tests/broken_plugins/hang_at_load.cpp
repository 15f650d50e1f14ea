// Never finishes loading: a static constructor sleeps forever, inside dlopen.
#include "minimal_scorer.hpp"

#include <chrono>
#include <thread>

namespace {
struct HangOnLoad {
    HangOnLoad() {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
} hang_on_load;

class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("hang-at-load");
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
