#include "terminal.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace grasp::cli {

namespace {

std::atomic<bool>* interrupted = nullptr;

void on_interrupt(int) {
    if (interrupted) interrupted->store(true);
}

}  // namespace

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}

void ProgressBar::draw(double fraction, std::string_view stage) const {
    if (!enabled_) return;
    const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 30.0);
    std::fprintf(stderr, "\r[%s%s] %3.0f%% %.*s\033[K", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(30 - filled), '.').c_str(), 100.0 * fraction,
                 static_cast<int>(stage.size()), stage.data());
}

void ProgressBar::clear() const {
    if (enabled_) std::fprintf(stderr, "\r\033[K");
}

InterruptGuard::InterruptGuard() {
    interrupted = flag_.get();
    std::signal(SIGINT, on_interrupt);
}

InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, SIG_DFL);
    interrupted = nullptr;
}

}  // namespace grasp::cli
