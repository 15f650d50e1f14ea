#include "tool_stand_in.hpp"

#include "stand_in_console.hpp"

#include <grasp/util/spawn.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace grasp::cell {

namespace pins = handler_tool::pins;

namespace {
using handler_tool::stand_in::parse_pin;
using handler_tool::stand_in::pin_name;

bool same(pins::Pin a, pins::Pin b) { return a.port == b.port && a.bit == b.bit; }

void apply_change(OutputLevels& levels, pins::Pin pin, bool level) {
    auto set_bit = [&](uint8_t bit) {
        levels.led = static_cast<uint8_t>(level ? levels.led | bit : levels.led & ~bit);
    };
    if (same(pin, pins::two_finger_relay)) levels.two_finger_relay = level;
    if (same(pin, pins::suction_relay)) levels.suction_relay = level;
    if (same(pin, pins::led_red)) set_bit(1);
    if (same(pin, pins::led_green)) set_bit(2);
    if (same(pin, pins::led_blue)) set_bit(4);
}
}  // namespace

ToolStandIn::ToolStandIn(std::vector<std::string> argv, std::chrono::milliseconds start_timeout) {
    int in_pipe[2], out_pipe[2];
    if (::pipe2(in_pipe, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
        const int error = errno;
        ::close(in_pipe[0]);
        ::close(in_pipe[1]);
        throw std::runtime_error(std::string("pipe: ") + std::strerror(error));
    }
    try {
        pid_ = spawn(argv, {.standard_input = in_pipe[0], .standard_output = out_pipe[1]});
    } catch (...) {
        for (const int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1]}) ::close(fd);
        throw;
    }
    ::close(in_pipe[0]);
    ::close(out_pipe[1]);
    to_child_ = in_pipe[1];
    from_child_ = out_pipe[0];
    reader_ = std::thread([this] { read_lines(); });
    std::unique_lock<std::mutex> lock(mutex_);
    if (!changed_.wait_for(lock, start_timeout, [&] { return !pty_.empty() || ended_; }) || pty_.empty()) {
        const std::string said = chatter_;
        lock.unlock();
        stop();
        throw std::runtime_error(argv[0] + " did not offer a pty within " + std::to_string(start_timeout.count()) +
                                 " ms" + (said.empty() ? std::string() : "; it said: " + said));
    }
}

ToolStandIn::~ToolStandIn() { stop(); }

void ToolStandIn::read_lines() {
    std::string pending;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(from_child_, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        pending.append(buffer, static_cast<std::size_t>(n));
        std::size_t end;
        while ((end = pending.find('\n')) != std::string::npos) {
            const std::string line = pending.substr(0, end);
            pending.erase(0, end + 1);
            std::istringstream words(line);
            std::string kind;
            words >> kind;
            std::lock_guard<std::mutex> lock(mutex_);
            if (kind == "PTY") {
                words >> pty_;
                ++pty_offers_;
            } else if (kind == "OUT") {  // all the pins of one instant, applied at once
                uint64_t time_us = 0;
                words >> time_us;
                std::string name;
                int level = 0;
                while (words >> name >> level) {
                    if (const auto pin = parse_pin(name)) {
                        apply_change(levels_, *pin, level != 0);
                        changes_.push_back({*pin, level != 0, time_us});
                    }
                }
                levels_seen_.push_back(levels_);
            } else if (kind == "UART") {
                words >> uart_baud_ >> uart_data_bits_;
            } else if (kind == "PULSED") {
                ++pulses_ended_;
            } else if (kind == "T") {
                words >> tool_time_us_;
                ++time_reports_;
            } else if (kind == "EXIT") {
                exit_line_ = line;
            } else if (chatter_.size() < 2000) {  // simavr's own lines, ERR: kept for error messages
                chatter_ += line + "\n";
            }
            changed_.notify_all();
        }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ended_ = true;
    changed_.notify_all();
}

std::string ToolStandIn::pty() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pty_;
}

std::string ToolStandIn::replug(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t offers = pty_offers_;
    lock.unlock();
    send("CABLE");
    lock.lock();
    if (!changed_.wait_for(lock, timeout, [&] { return pty_offers_ > offers || ended_; }) || pty_offers_ == offers) {
        throw std::runtime_error("the stand-in offered no new pty after CABLE");
    }
    return pty_;
}

uint64_t ToolStandIn::tool_time_us(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t before = time_reports_;
    lock.unlock();
    send("TIME");
    lock.lock();
    if (!changed_.wait_for(lock, timeout, [&] { return time_reports_ > before || ended_; }) ||
        time_reports_ == before) {
        throw std::runtime_error("the stand-in did not tell its time");
    }
    return tool_time_us_;
}

void ToolStandIn::pause(uint32_t ms, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    const uint64_t until = tool_time_us() + 1000ull * ms;
    while (tool_time_us() < until) {
        if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error("the tool's clock stood still");
        std::this_thread::sleep_for(std::chrono::milliseconds(std::min<uint32_t>(ms, 5)));
    }
}

void ToolStandIn::send(const std::string& command) {
    const std::string line = command + "\n";
    if (to_child_ < 0 || ::write(to_child_, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
        throw std::runtime_error("the tool stand-in is gone (sending " + command + ")");
    }
}

void ToolStandIn::press(pins::Pin button, uint32_t ms) {
    send("PULSE " + pin_name(button) + " 0 " + std::to_string(ms));
}
void ToolStandIn::hold(pins::Pin button) { send("IN " + pin_name(button) + " 0"); }
void ToolStandIn::release(pins::Pin button) { send("IN " + pin_name(button) + " 1"); }

OutputLevels ToolStandIn::levels() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return levels_;
}

std::vector<OutputChange> ToolStandIn::changes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return changes_;
}

std::vector<OutputLevels> ToolStandIn::levels_seen() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return levels_seen_;
}

unsigned ToolStandIn::uart_baud() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return uart_baud_;
}

unsigned ToolStandIn::uart_data_bits() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return uart_data_bits_;
}

std::size_t ToolStandIn::pulses_ended() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pulses_ended_;
}

bool ToolStandIn::running() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return !ended_;
}

bool ToolStandIn::wait_for(const std::function<bool(const OutputLevels&)>& condition,
                           std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return condition(levels_); });
}

bool ToolStandIn::wait_for_changes(std::size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t target = changes_.size() + count;
    return changed_.wait_for(lock, timeout, [&] { return changes_.size() >= target || ended_; }) &&
           changes_.size() >= target;
}

ToolStandIn::End ToolStandIn::stop() {
    if (pid_ > 0) {
        if (to_child_ >= 0) {
            const char quit[] = "QUIT\n";
            (void)!::write(to_child_, quit, sizeof quit - 1);
            ::close(to_child_);
            to_child_ = -1;
        }
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait_for(lock, std::chrono::seconds(5), [&] { return ended_; });
        }
        ::kill(-pid_, SIGKILL);  // whatever is left of its group; harmless when it has exited
        int status = 0;
        ::waitpid(pid_, &status, 0);
        end_.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        pid_ = -1;
    }
    if (reader_.joinable()) reader_.join();
    if (from_child_ >= 0) {
        ::close(from_child_);
        from_child_ = -1;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    end_.exit_line = exit_line_;
    return end_;
}

}  // namespace grasp::cell
