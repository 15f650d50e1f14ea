// Never returns from its constructor.
#include "minimal_scorer.hpp"

#include <chrono>
#include <thread>

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    static constexpr auto metadata = BROKEN_METADATA("hang-in-create");
    Scorer(const grasp::sdk::Host& host, const nlohmann::json& config) : MinimalScorer(host, config) {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
