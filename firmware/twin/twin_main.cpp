// handler-tool-twin: the handler tool's firmware logic compiled for the host, behind a pty, on the wall clock. The
// daemon can be developed and demonstrated with it where simavr is not installed; it runs the same MainLoop as the
// firmware and speaks the same console as handler-tool-sim, and the end-to-end tests check that both answer every
// scenario alike.
#include "stand_in_console.hpp"
#include "main_loop.hpp"

#include <chrono>
#include <cstdio>
#include <poll.h>
#include <string>
#include <thread>

namespace {

using namespace handler_tool;
using Clock = std::chrono::steady_clock;

// The board the twin's MainLoop runs on: a pty for the UART, levels set by console commands for the buttons.
struct TwinBoard {
    static inline Clock::time_point started = Clock::now();
    static inline std::deque<uint8_t> from_host, to_host;
    static inline bool grasp_level = true, save_level = true;  // pulled up: released
    static inline bool levels[5] = {};

    static uint64_t now_us() {
        return static_cast<uint64_t>(
            std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - started).count());
    }
    static uint32_t now() { return static_cast<uint32_t>(now_us() / 1000); }
    static bool read_byte(uint8_t& byte) {
        if (from_host.empty()) return false;
        byte = from_host.front();
        from_host.pop_front();
        return true;
    }
    static void write_byte(uint8_t byte) { to_host.push_back(byte); }
    static bool grasp_pressed() { return !grasp_level; }
    static bool save_pressed() { return !save_level; }
    static void apply(const Outputs& o) {
        const bool wanted[5] = {o.two_finger_relay, o.suction_relay, (o.led & 1) != 0, (o.led & 2) != 0,
                                (o.led & 4) != 0};
        std::vector<stand_in::PinLevel> changed;
        for (int i = 0; i < 5; ++i) {
            if (wanted[i] == levels[i]) continue;
            levels[i] = wanted[i];
            changed.push_back({stand_in::outputs[i], wanted[i]});
        }
        if (!changed.empty()) stand_in::report_outputs(changed, now_us());
    }
    static bool& level_of(pins::Pin pin) {
        return pin.port == pins::grasp_button.port && pin.bit == pins::grasp_button.bit ? grasp_level : save_level;
    }
};

// The console's commands on the twin: buttons are levels, a pulse ends on the wall clock.
class TwinConsoleBoard final : public stand_in::Board {
public:
    explicit TwinConsoleBoard(bool running) : running_(running) {}
    bool running() const { return running_; }

    void go() override {
        if (!running_) TwinBoard::started = Clock::now();  // the tool's clock starts at power-up, as the sim's
        running_ = true;
    }
    void drive(pins::Pin pin, bool level) override { TwinBoard::level_of(pin) = level; }
    void pulse(pins::Pin pin, bool level, uint32_t ms) override {
        drive(pin, level);
        pulses_.push_back({pin, !level, now_us() + ms * 1000ull});
    }
    uint64_t now_us() const override { return TwinBoard::now_us(); }

    void end_due_pulses() {
        for (auto it = pulses_.begin(); it != pulses_.end();) {
            if (now_us() >= it->until_us) {
                drive(it->pin, it->restore);
                stand_in::report_pulse_end(it->pin, now_us());
                it = pulses_.erase(it);
            } else {
                ++it;
            }
        }
    }

private:
    struct PendingPulse {
        pins::Pin pin;
        bool restore;
        uint64_t until_us;
    };
    bool running_;
    std::vector<PendingPulse> pulses_;
};

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    bool wait_go = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--wait-go") {
            wait_go = true;
        } else if (a != "--realtime") {  // the twin always runs on the wall clock; accepted for the sim's command line
            std::fprintf(stderr, "usage: handler-tool-twin [--wait-go]\n");
            return 2;
        }
    }
    stand_in::Console console;
    stand_in::report_uart(115200, 8);  // nominal: the twin has no baud-rate register to get wrong
    static MainLoop<TwinBoard> loop;
    TwinConsoleBoard board(!wait_go);
    const auto wall_start = Clock::now();
    while (console.serve(board)) {
        if (!board.running()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            continue;
        }
        board.end_due_pulses();
        console.pty().read_from_host(TwinBoard::from_host);
        loop.step();
        console.pty().write_to_host(TwinBoard::to_host);
        // The firmware samples its buttons every millisecond; the twin wakes as often, or when the host writes.
        pollfd fd{console.pty().master(), POLLIN, 0};
        ::poll(&fd, 1, 1);
    }
    console.pty().write_to_host(TwinBoard::to_host);
    const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    stand_in::report_exit("quit", static_cast<double>(TwinBoard::now_us()) / 1e6, wall_s);
    return 0;
}
