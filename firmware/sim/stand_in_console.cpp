#include "stand_in_console.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <termios.h>
#include <thread>
#include <unistd.h>

namespace handler_tool::stand_in {

std::string pin_name(pins::Pin pin) { return "D" + std::to_string(pin.port == pins::Port::d ? pin.bit : pin.bit + 8); }

std::optional<pins::Pin> parse_pin(const std::string& name) {
    for (const pins::Pin& pin : inputs) {
        if (pin_name(pin) == name) return pin;
    }
    for (const pins::Pin& pin : outputs) {
        if (pin_name(pin) == name) return pin;
    }
    return std::nullopt;
}

std::optional<Command> parse_command(const std::string& line, std::string& error) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    Command c;
    if (word == "GO") {
        c.kind = Command::Kind::go;
    } else if (word == "TIME") {
        c.kind = Command::Kind::time;
    } else if (word == "QUIT") {
        c.kind = Command::Kind::quit;
    } else if (word == "CABLE") {
        c.kind = Command::Kind::cable;
    } else if (word == "IN" || word == "PULSE") {
        c.kind = word == "IN" ? Command::Kind::set_input : Command::Kind::pulse;
        std::string pin;
        int level = -1;
        in >> pin >> level;
        const auto parsed = parse_pin(pin);
        bool is_input = false;
        for (const pins::Pin& p : inputs)
            is_input = is_input || (parsed && p.port == parsed->port && p.bit == parsed->bit);
        if (!is_input) {
            error = "'" + pin + "' is not an input of the tool (D2 grasp, D3 save)";
            return std::nullopt;
        }
        if (level != 0 && level != 1) {
            error = "the level must be 0 or 1 in '" + line + "'";
            return std::nullopt;
        }
        c.pin = *parsed;
        c.level = level == 1;
        if (c.kind == Command::Kind::pulse && !(in >> c.ms)) {
            error = "PULSE needs a duration in ms: '" + line + "'";
            return std::nullopt;
        }
    } else {
        error = "unknown command '" + line + "' (GO, IN, PULSE, TIME, CABLE, QUIT)";
        return std::nullopt;
    }
    return c;
}

CommandReader::CommandReader() : shared_(std::make_shared<Shared>()) {
    std::thread([shared = shared_] {
        std::string line;
        while (std::getline(std::cin, line)) {
            if (line.empty()) continue;
            std::string error;
            const auto command = parse_command(line, error);
            if (!command) {
                report_error(error);
                continue;
            }
            std::lock_guard<std::mutex> lock(shared->mutex);
            shared->queue.push_back(*command);
        }
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->queue.push_back(Command{});  // QUIT
    }).detach();  // blocked in getline until stdin closes; the process may end without waiting for it
}

std::vector<Command> CommandReader::take() {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    std::vector<Command> out;
    out.swap(shared_->queue);
    return out;
}

Console::Console() { report_ready(pty_.path()); }

bool Console::serve(Board& board) {
    for (const Command& c : commands_.take()) {
        if (quit_) break;
        switch (c.kind) {
        case Command::Kind::go:
            board.go();
            break;
        case Command::Kind::set_input:
            board.drive(c.pin, c.level);
            break;
        case Command::Kind::pulse:
            board.pulse(c.pin, c.level, c.ms);
            break;
        case Command::Kind::time:
            report_time(board.now_us());
            break;
        case Command::Kind::cable:
            pty_.replug();
            report_ready(pty_.path());
            break;
        case Command::Kind::quit:
            quit_ = true;
            break;
        }
    }
    return !quit_;
}

PtyPort::PtyPort() { open(); }

PtyPort::~PtyPort() { close(); }

void PtyPort::replug() {
    close();
    open();
}

void PtyPort::open() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
        throw std::runtime_error(std::string("cannot create a pty: ") + std::strerror(errno));
    }
    path_ = ::ptsname(master_);
    kept_slave_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY);
    if (kept_slave_ < 0) throw std::runtime_error("cannot open " + path_ + ": " + std::strerror(errno));
    termios raw{};
    ::tcgetattr(kept_slave_, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(kept_slave_, TCSANOW, &raw);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
}

void PtyPort::close() {
    if (kept_slave_ >= 0) ::close(kept_slave_);
    if (master_ >= 0) ::close(master_);
    kept_slave_ = master_ = -1;
}

void PtyPort::read_from_host(std::deque<uint8_t>& into) {
    uint8_t buffer[512];
    for (;;) {
        const ssize_t n = ::read(master_, buffer, sizeof buffer);
        if (n <= 0) return;
        into.insert(into.end(), buffer, buffer + n);
    }
}

void PtyPort::write_to_host(std::deque<uint8_t>& from) {
    uint8_t buffer[512];
    while (!from.empty()) {
        std::size_t n = 0;
        for (; n < sizeof buffer && n < from.size(); ++n) buffer[n] = from[n];
        const ssize_t written = ::write(master_, buffer, n);
        if (written <= 0) return;  // full: the rest waits for the next pass
        from.erase(from.begin(), from.begin() + written);
    }
}

namespace {
void line(const std::string& text) {
    std::fputs((text + "\n").c_str(),
               stdout);  // one call: stdio locks it, so the reader thread's lines never interleave
    std::fflush(stdout);
}
}  // namespace

void report_ready(const std::string& pty_path) { line("PTY " + pty_path); }

void report_outputs(const std::vector<PinLevel>& changed, uint64_t time_us) {
    std::string text = "OUT " + std::to_string(time_us);
    for (const PinLevel& c : changed) text += " " + pin_name(c.pin) + (c.level ? " 1" : " 0");
    line(text);
}

void report_uart(unsigned baud, unsigned data_bits) {
    line("UART " + std::to_string(baud) + " " + std::to_string(data_bits));
}

void report_pulse_end(pins::Pin pin, uint64_t time_us) {
    line("PULSED " + pin_name(pin) + " " + std::to_string(time_us));
}

void report_time(uint64_t time_us) { line("T " + std::to_string(time_us)); }

void report_error(const std::string& message) { line("ERR " + message); }

void report_exit(const std::string& reason, double tool_s, double wall_s) {
    char text[160];
    std::snprintf(text, sizeof text, "EXIT %s tool_s=%.3f wall_s=%.3f", reason.c_str(), tool_s, wall_s);
    line(text);
}

}  // namespace handler_tool::stand_in
