// The handler tool on a serial port (a Nano's USB serial, or a pty from the simulator or the twin): LibSerial opens
// and configures the port (115200 8N1, no flow control), the protocol codec frames the bytes, HostLink keeps the
// session. Single-threaded: the owner calls pump() from its loop.
#pragma once

#include "grasp/tool_link/host_link.hpp"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace LibSerial {
class SerialPort;
}

namespace grasp::tool_link {

class ToolLinkError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class SerialTool {
public:
    explicit SerialTool(std::string device, HostLink::Timing timing = {});
    ~SerialTool();
    SerialTool(const SerialTool&) = delete;
    SerialTool& operator=(const SerialTool&) = delete;

    // Opens the port and starts the handshake. Throws ToolLinkError naming the device.
    void open();
    void close();
    bool is_open() const;

    // Moves bytes both ways and runs the link's timers for up to `budget`, returning early when `done` says so (it
    // is checked after every event). Returns whether `done` was satisfied. A port that fails (cable pulled) is
    // closed and reported as a link_lost event.
    bool pump(Millis budget, const std::function<bool(const ToolEvent&)>& done = {});

    // One pass without waiting: what has arrived is read, what is due is written, events are collected. For an
    // event loop that waits on native_handle() and a timer itself.
    void service();
    int native_handle() const;

    HostLink& link() { return link_; }
    const std::string& device() const { return device_; }
    // Everything received since the last call.
    std::vector<ToolEvent> take_events();
    // Frames dropped by the decoder (noise, bad checksums) since open.
    uint32_t dropped_frames() const { return decoder_.dropped(); }

private:
    void write_pending(Millis now);
    void read_available(Millis now);
    void fail(const std::string& what);

    std::string device_;
    HostLink link_;
    std::unique_ptr<LibSerial::SerialPort> port_;
    handler_protocol::Decoder decoder_;
    std::vector<ToolEvent> events_;
};

Millis steady_now();

}  // namespace grasp::tool_link
