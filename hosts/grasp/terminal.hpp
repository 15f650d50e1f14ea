// What the long-running subcommands (synth, evaluate) share on a terminal: a progress bar on stderr, and Ctrl-C
// turned into a request to stop, so that they can stop between steps and write nothing half-done.
#pragma once

#include <atomic>
#include <memory>
#include <string_view>

namespace grasp::cli {

// Draws "[####......]  40% stage" over the previous bar when stderr is a terminal and `enabled`; clear() wipes it.
class ProgressBar {
public:
    explicit ProgressBar(bool enabled);
    void draw(double fraction, std::string_view stage) const;
    void clear() const;

private:
    bool enabled_;
};

// While it lives, SIGINT sets requested() instead of ending the process.
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    bool requested() const { return flag_->load(); }
    std::shared_ptr<std::atomic<bool>> flag() const { return flag_; }

private:
    std::shared_ptr<std::atomic<bool>> flag_ = std::make_shared<std::atomic<bool>>(false);
};

}  // namespace grasp::cli
