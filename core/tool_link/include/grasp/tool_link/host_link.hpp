// The host's end of the handler tool's link layer (docs/protocol/handler-tool.md §2–4): sequence numbers, acks and
// retries, heartbeat, loss detection and handshake retries. No I/O and no clock of its own: frames and time come in,
// frames and events go out, so it is tested against the tool's own logic in process and drives a serial port or a
// pty in the hosts.
#pragma once

#include "handler_protocol.hpp"

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace grasp::tool_link {

using Millis = std::chrono::milliseconds;  // since an arbitrary epoch (steady clock)

struct FirmwareInfo {
    uint8_t protocol_version = 0, major = 0, minor = 0, patch = 0;
    uint16_t capabilities = 0;
    std::string version() const;  // "1.0.0"
};

struct ToolEvent {
    enum class Kind {
        connected,     // hello_reply: `firmware` is set
        state_report,  // `state`, `gripper_type`, `outputs`
        save_request,
        cancel_request,
        refused,    // the tool nak'ed one of our messages: `refused_type`, `refusal`
        link_lost,  // nothing heard for the loss timeout, or a message went unacknowledged; `undelivered` dropped
    };
    explicit ToolEvent(Kind what) : kind(what) {}
    Kind kind;
    FirmwareInfo firmware;
    uint8_t state = 0, gripper_type = 0, outputs = 0;
    uint8_t refused_type = 0, refusal = 0;
    std::size_t undelivered = 0;
    std::string detail;  // link_lost: why
};

const char* state_name(uint8_t state);
const char* reason_name(uint8_t reason);
const char* refusal_name(uint8_t refusal);

class HostLink {
public:
    struct Timing {
        Millis retry{handler_protocol::timing::retry_ms};
        int max_retries = handler_protocol::timing::max_retries;
        Millis heartbeat{handler_protocol::timing::heartbeat_ms};
        Millis loss_timeout{handler_protocol::timing::loss_timeout_ms};
        Millis handshake_retry{1000};
    };

    explicit HostLink(Timing timing);
    HostLink() : HostLink(Timing{}) {}

    // Starts (or restarts, after a reopened port) the session with hello; until a hello_reply arrives, hello is
    // repeated every handshake_retry.
    void connect(Millis now);
    // Queues a reliable message; they leave one at a time, in order.
    void send(uint8_t type, std::vector<uint8_t> payload);
    void receive(const handler_protocol::Message& message, Millis now);
    // The next frame to write now, if any. Call until it returns nothing, then again when time has passed.
    std::optional<handler_protocol::Message> next_outgoing(Millis now);
    std::vector<ToolEvent> take_events();

    bool connected() const { return connected_; }
    // True when nothing waits to be sent or acknowledged.
    bool idle() const { return queue_.empty(); }
    const FirmwareInfo& firmware() const { return firmware_; }

private:
    struct Outgoing {
        handler_protocol::Message message;
        bool in_flight = false;
        Millis sent{0};
        int retries = 0;
    };
    void lose(Millis now, std::string why);
    void control(uint8_t type, std::vector<uint8_t> payload);
    void accept_from_tool(const handler_protocol::Message& message);

    Timing timing_;
    bool started_ = false, connected_ = false;
    Millis last_heard_{0}, last_sent_{0}, last_hello_{0};
    uint8_t next_seq_ = 1, last_accepted_seq_ = 0;
    std::deque<Outgoing> queue_;
    std::deque<handler_protocol::Message> control_;
    std::vector<ToolEvent> events_;
    FirmwareInfo firmware_;
};

}  // namespace grasp::tool_link
