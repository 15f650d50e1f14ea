// The console both stand-ins for a real handler tool share (the simavr harness running the firmware ELF, and the
// software twin): the tool's serial port appears as a pty, and a test drives the buttons and watches the outputs
// through line commands on stdin and line reports on stdout (README.md in this folder).
#pragma once

#include "pins.hpp"

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace handler_tool::stand_in {

// Nano pin names: D0..D7 are port D, D8..D13 port B.
std::string pin_name(pins::Pin pin);
std::optional<pins::Pin> parse_pin(const std::string& name);

constexpr pins::Pin inputs[] = {pins::grasp_button, pins::save_button};
constexpr pins::Pin outputs[] = {pins::two_finger_relay, pins::suction_relay, pins::led_red, pins::led_green,
                                 pins::led_blue};

struct Command {
    enum class Kind { go, set_input, pulse, time, cable, quit };
    Kind kind = Kind::quit;
    pins::Pin pin{pins::Port::d, 0};
    bool level = true;
    uint32_t ms = 0;  // pulse: how long the pin is held at `level` before it returns, in the tool's time
};

// Parses one line: GO, IN <pin> <0|1>, PULSE <pin> <0|1> <ms>, TIME, CABLE, QUIT. Only the tool's input pins are
// accepted.
std::optional<Command> parse_command(const std::string& line, std::string& error);

// Reads stdin on a thread of its own and queues commands; the simulation thread takes them when it is ready, so
// the simulator is only ever touched from one thread. End of input is a QUIT.
class CommandReader {
public:
    CommandReader();
    std::vector<Command> take();

private:
    struct Shared {
        std::mutex mutex;
        std::vector<Command> queue;
    };
    std::shared_ptr<Shared> shared_;  // shared with the reader thread, which may outlive this object
};

// The pty a host opens as the tool's serial port. One slave descriptor stays open here, so a host may close and
// reopen the port (an unplugged cable) without the master seeing a hang-up.
class PtyPort {
public:
    PtyPort();
    ~PtyPort();
    PtyPort(const PtyPort&) = delete;
    PtyPort& operator=(const PtyPort&) = delete;

    const std::string& path() const { return path_; }
    // A pulled cable: closes this pty (the host's end hangs up) and opens another, at a new path.
    void replug();
    int master() const { return master_; }
    // Appends what the host wrote (nonblocking).
    void read_from_host(std::deque<uint8_t>& into);
    // Writes as much of `from` as the pty takes now and keeps the rest: nothing is dropped.
    void write_to_host(std::deque<uint8_t>& from);

private:
    void open();
    void close();
    int master_ = -1, kept_slave_ = -1;
    std::string path_;
};

// What a stand-in does for the commands whose effect depends on what runs the tool's logic (the firmware in simavr,
// the twin's MainLoop): the console serves TIME, CABLE and QUIT itself.
class Board {
public:
    virtual ~Board() = default;
    virtual void go() = 0;                                           // GO
    virtual void drive(pins::Pin pin, bool level) = 0;               // IN
    virtual void pulse(pins::Pin pin, bool level, uint32_t ms) = 0;  // PULSE: drive, then back after ms of tool time
    virtual uint64_t now_us() const = 0;                             // the tool's time, for TIME
};

// The console of one stand-in: the pty offered as the tool's serial port (reported with a PTY line when made) and
// the commands read from stdin, dispatched to a Board.
class Console {
public:
    Console();
    PtyPort& pty() { return pty_; }
    // Runs the commands that came since the last call; false once QUIT (or the end of stdin) has come.
    bool serve(Board& board);

private:
    PtyPort pty_;
    CommandReader commands_;
    bool quit_ = false;
};

// Reports lines on stdout, line-buffered so a test sees them at once.
void report_ready(const std::string& pty_path);  // PTY <path>
struct PinLevel {
    pins::Pin pin;
    bool level;
};
// The outputs that changed at one instant of the tool's time, in one line, so that a reader never sees half of a
// colour change (an LED going from off to magenta is never red).
void report_outputs(const std::vector<PinLevel>& changed, uint64_t time_us);  // OUT <us> <pin> <0|1> [<pin> <0|1>]…
void report_uart(unsigned baud, unsigned data_bits);                          // UART <baud> <bits>
void report_pulse_end(pins::Pin pin, uint64_t time_us);                       // PULSED <pin> <us>
void report_time(uint64_t time_us);                                           // T <us>
void report_error(const std::string& message);                                // ERR <message>
void report_exit(const std::string& reason, double tool_s, double wall_s);    // EXIT <reason> tool_s=.. wall_s=..

}  // namespace handler_tool::stand_in
