// Leaks 64 KiB every time an instance is created.
#include "minimal_scorer.hpp"

#include <cstdlib>
#include <cstring>

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    static constexpr auto metadata = BROKEN_METADATA("leaks-per-instance");
    Scorer(const grasp::sdk::Host& host, const nlohmann::json& config) : MinimalScorer(host, config) {
        void* lost = std::malloc(64 * 1024);
        std::memset(lost, 1, 64 * 1024);
        sink = lost;  // overwritten by the next instance, so the block becomes unreachable
    }
    static inline void* volatile sink = nullptr;
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
