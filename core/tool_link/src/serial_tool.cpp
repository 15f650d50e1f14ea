#include "grasp/tool_link/serial_tool.hpp"

#include <libserial/SerialPort.h>

#include <algorithm>
#include <poll.h>
#include <unistd.h>
#include <utility>

namespace grasp::tool_link {

Millis steady_now() { return std::chrono::duration_cast<Millis>(std::chrono::steady_clock::now().time_since_epoch()); }

namespace {
// LibSerial 1.0 calls std::terminate when it closes a port whose device has gone (it restores the old line settings
// in a noexcept path, and that fails with EIO): an unplugged cable would end the daemon. So its Close is never
// called: the descriptor is closed here and the object parked where it is never destroyed (a few bytes per close).
void bury(std::unique_ptr<LibSerial::SerialPort> port) {
    static auto* graveyard = new std::vector<std::unique_ptr<LibSerial::SerialPort>>();
    ::close(port->GetFileDescriptor());
    graveyard->push_back(std::move(port));
}
}  // namespace

SerialTool::SerialTool(std::string device, HostLink::Timing timing) : device_(std::move(device)), link_(timing) {}

SerialTool::~SerialTool() { close(); }

void SerialTool::open() {
    auto port = std::make_unique<LibSerial::SerialPort>();
    try {
        port->Open(device_);
        port->SetBaudRate(LibSerial::BaudRate::BAUD_115200);
        port->SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
        port->SetParity(LibSerial::Parity::PARITY_NONE);
        port->SetStopBits(LibSerial::StopBits::STOP_BITS_1);
        port->SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
    } catch (const std::exception& e) {
        if (port->IsOpen()) bury(std::move(port));
        throw ToolLinkError("cannot open the handler tool's port " + device_ + ": " + e.what());
    }
    // Modem lines (DTR, RTS) are not part of the protocol, and ptys have none: they are not touched.
    port_ = std::move(port);
    decoder_ = handler_protocol::Decoder();
    link_.connect(steady_now());
}

void SerialTool::close() {
    if (port_) bury(std::move(port_));
}

bool SerialTool::is_open() const { return port_ != nullptr; }

void SerialTool::fail(const std::string& what) {
    close();
    ToolEvent event(ToolEvent::Kind::link_lost);
    event.detail = device_ + ": " + what;
    events_.push_back(event);
}

void SerialTool::write_pending(Millis now) {
    LibSerial::DataBuffer bytes;
    uint8_t frame[handler_protocol::max_frame];
    while (auto message = link_.next_outgoing(now)) {
        const uint16_t length = handler_protocol::encode(*message, frame, sizeof frame);
        bytes.insert(bytes.end(), frame, frame + length);
    }
    if (bytes.empty()) return;
    port_->Write(bytes);
}

void SerialTool::read_available(Millis now) {
    const int available = port_->GetNumberOfBytesAvailable();
    if (available <= 0) return;
    LibSerial::DataBuffer bytes;
    port_->Read(bytes, static_cast<std::size_t>(available), 100);
    handler_protocol::Message message;
    for (uint8_t byte : bytes) {
        if (decoder_.feed(byte, message) == handler_protocol::Decoder::complete) link_.receive(message, now);
    }
}

bool SerialTool::pump(Millis budget, const std::function<bool(const ToolEvent&)>& done) {
    const Millis deadline = steady_now() + budget;
    std::size_t checked = events_.size();
    for (;;) {
        service();
        for (; checked < events_.size(); ++checked) {
            if (done && done(events_[checked])) return true;
        }
        const Millis now = steady_now();
        if (now >= deadline || !port_) return false;
        // Sleep until bytes arrive or the link's next timer (retries are 100 ms apart, heartbeats 250 ms) is due.
        pollfd fd{port_->GetFileDescriptor(), POLLIN, 0};
        const auto wait = std::min<Millis>(deadline - now, Millis(10));
        if (::poll(&fd, 1, static_cast<int>(wait.count())) > 0 && (fd.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 &&
            (fd.revents & POLLIN) == 0) {
            fail("the port hung up");
        }
    }
}

void SerialTool::service() {
    if (!port_) return;
    const Millis now = steady_now();
    try {
        read_available(now);
        write_pending(now);
    } catch (const std::exception& e) {
        fail(e.what());
    }
    for (ToolEvent& event : link_.take_events()) events_.push_back(std::move(event));
}

int SerialTool::native_handle() const { return port_ ? port_->GetFileDescriptor() : -1; }

std::vector<ToolEvent> SerialTool::take_events() { return std::exchange(events_, {}); }

}  // namespace grasp::tool_link
