// Claims to be thread-safe, but discards every candidate it scores while another call on the same instance runs (as
// a plugin sharing a scratch buffer between calls would corrupt them). No data race: the fault is deterministic
// whenever two calls overlap, and invisible to one thread.
#include "minimal_scorer.hpp"

#include <atomic>
#include <chrono>
#include <thread>

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("not-reentrant").flags(GRASP_FLAG_THREAD_SAFE);
    void score(const grasp_scoring_context&, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        const bool alone = active_.fetch_add(1) == 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // long enough for two threads' calls to meet
        const bool still_alone = active_.load() == 1;
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            output.costs[i] = 1.0;
            output.verdicts[i] = alone && still_alone ? GRASP_VERDICT_KEEP : busy_verdict;
        }
        active_.fetch_sub(1);
    }
    const char* describe_verdict(int32_t verdict) const override {
        return verdict == busy_verdict ? "scored while another call was running" : nullptr;
    }

private:
    static constexpr int32_t busy_verdict = 1;
    std::atomic<int> active_{0};
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
