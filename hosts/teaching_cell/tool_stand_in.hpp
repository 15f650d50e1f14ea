// The host's side of the tool stand-ins' console (firmware/sim/README.md): starts handler-tool-sim or
// handler-tool-twin in a process group of its own, learns the pty, presses buttons and watches the outputs. The
// end-to-end tests use it, and so does the demo's scripted operator.
#pragma once

#include "pins.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace grasp::cell {

struct OutputChange {
    handler_tool::pins::Pin pin;
    bool level;
    uint64_t time_us;  // the tool's time (simulated for the ELF)
};

// The levels of the outputs now, by name.
struct OutputLevels {
    bool two_finger_relay = false, suction_relay = false;
    uint8_t led = 0;  // bit 0 red, 1 green, 2 blue
};

class ToolStandIn {
public:
    // Runs `argv` (argv[0] a path) and waits up to `start_timeout` for its PTY line; throws std::runtime_error with
    // what the program printed when it does not come.
    explicit ToolStandIn(std::vector<std::string> argv,
                         std::chrono::milliseconds start_timeout = std::chrono::seconds(10));
    ~ToolStandIn();
    ToolStandIn(const ToolStandIn&) = delete;
    ToolStandIn& operator=(const ToolStandIn&) = delete;

    std::string pty() const;
    // Pulls the cable and plugs it back (CABLE): returns the new pty once the stand-in offers it, which may have the
    // old one's name (the kernel reuses a pty's number once nobody holds it, as a replugged USB adaptor gets its old
    // name). The timeout bounds a hang only: under the sanitizers on a loaded machine the twin once took over 5 s.
    std::string replug(std::chrono::milliseconds timeout = std::chrono::seconds(30));
    void send(const std::string& command);
    void go() { send("GO"); }
    // Holds a button down for `ms` of the tool's time, then lets go.
    void press(handler_tool::pins::Pin button, uint32_t ms = 60);
    void hold(handler_tool::pins::Pin button);
    void release(handler_tool::pins::Pin button);

    OutputLevels levels() const;
    std::vector<OutputChange> changes() const;
    // Every state of the outputs a reader could have seen, in order: one per instant the tool changed them.
    std::vector<OutputLevels> levels_seen() const;
    // Waits until `condition` holds for the outputs (checked at each change); false after `timeout`.
    bool wait_for(const std::function<bool(const OutputLevels&)>& condition, std::chrono::milliseconds timeout);
    // Waits until some output has changed `count` times since the call (a blinking LED), false after `timeout`.
    bool wait_for_changes(std::size_t count, std::chrono::milliseconds timeout);
    // The UART settings the tool reported (baud, data bits); 0 until it has sent its first byte.
    unsigned uart_baud() const;
    unsigned uart_data_bits() const;
    // How many PULSEs have ended (the button let go).
    std::size_t pulses_ended() const;
    // The tool's clock (TIME), in microseconds: simulated for the firmware in simavr, which runs slower than the wall
    // clock on a loaded machine. Throws std::runtime_error when the stand-in does not answer within `timeout`.
    uint64_t tool_time_us(std::chrono::milliseconds timeout = std::chrono::seconds(5));
    // Returns once `ms` of the tool's time have passed (an operator's pause, as the firmware sees it).
    void pause(uint32_t ms, std::chrono::milliseconds timeout = std::chrono::seconds(30));
    bool running() const;
    struct End {
        std::string exit_line;  // "EXIT quit tool_s=… wall_s=…", empty if it printed none
        int exit_code = -1;     // -1 when a signal ended it
    };
    // Stops it (QUIT, then SIGKILL to its group after a second) and says how it ended; later calls repeat the answer.
    End stop();

private:
    void read_lines();

    int pid_ = -1, to_child_ = -1, from_child_ = -1;
    std::string pty_;
    std::size_t pty_offers_ = 0;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    OutputLevels levels_;
    std::vector<OutputChange> changes_;
    std::vector<OutputLevels> levels_seen_;
    std::string exit_line_, chatter_;
    End end_;
    bool ended_ = false;
    std::size_t pulses_ended_ = 0, time_reports_ = 0;
    uint64_t tool_time_us_ = 0;
    unsigned uart_baud_ = 0, uart_data_bits_ = 0;
    std::thread reader_;
};

}  // namespace grasp::cell
