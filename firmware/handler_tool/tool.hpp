// The handler tool's logic (docs/domain.md §5, thesis Figure 4.7 and Table 4.1): the Moore machine, button debouncing
// and hold timing, and the protocol's link layer (sequence numbers, acknowledgement and retries, heartbeat, link loss).
// Portable C++14 with <stdint.h> only and no clock of its own: time comes in as milliseconds, so the same code runs in
// the firmware (avr-g++) and in host tests (g++, sanitizers).
#ifndef GRASP_HANDLER_TOOL_HPP
#define GRASP_HANDLER_TOOL_HPP

#include "handler_protocol.hpp"

namespace handler_tool {

constexpr uint8_t firmware_major = 1, firmware_minor = 0, firmware_patch = 0;
// Capabilities of this firmware (docs/protocol/handler-tool.md §3).
constexpr uint16_t capabilities = 0x0F;

// LED colours: bit 0 red, bit 1 green, bit 2 blue.
namespace colour {
constexpr uint8_t off = 0, red = 1, green = 2, yellow = 3, blue = 4, magenta = 5, cyan = 6, white = 7;
}  // namespace colour

struct Outputs {
    uint8_t led = colour::off;  // the colour lit now (blinking already applied)
    bool two_finger_relay = false;
    bool suction_relay = false;
    bool save_request = false;  // Table 4.1's outputs, for the state report
    bool remove_request = false;
};

struct Timing {
    uint16_t hold_ms = 1000;
    uint16_t slow_blink_ms = 500;  // half-period
    uint16_t fast_blink_ms = 150;
    uint16_t heartbeat_timeout_ms = handler_protocol::timing::loss_timeout_ms;
    uint16_t debounce_ms = 20;
};

// A push button: a level is accepted after it has been stable for the debounce time.
class Button {
public:
    // Returns true once when the debounced button becomes pressed.
    bool update(bool raw_pressed, uint32_t now, uint16_t debounce_ms);
    bool pressed() const { return stable_; }
    uint32_t pressed_since() const { return stable_since_; }

private:
    bool stable_ = false, candidate_ = false;
    uint32_t candidate_since_ = 0, stable_since_ = 0;
};

class Tool {
public:
    // Buttons as sampled now (true = pressed) and the time; call often (every millisecond on the Nano).
    void tick(uint32_t now, bool grasp_raw, bool save_raw);
    // A message decoded from the host.
    void receive(const handler_protocol::Message& message, uint32_t now);
    // The next message to send, if any (the caller encodes and writes it).
    bool next_outgoing(handler_protocol::Message& out, uint32_t now);

    uint8_t state() const { return state_; }
    uint8_t gripper_type() const { return gripper_type_; }
    Outputs outputs(uint32_t now) const;
    const Timing& timing() const { return timing_; }
    bool link_lost() const { return state_ == handler_protocol::state::host_lost; }

private:
    void enter(uint8_t state);
    void lose_link();
    void send_reliable(uint8_t type, const uint8_t* payload, uint8_t length);
    void send_control(uint8_t type, const uint8_t* payload, uint8_t length);
    void handle(const handler_protocol::Message& message);
    void refuse(const handler_protocol::Message& message, uint8_t refusal);
    void report_state();

    uint8_t state_ = handler_protocol::state::waiting_server;
    uint8_t state_before_loss_ = handler_protocol::state::waiting_server;
    uint8_t gripper_type_ = 0;
    Timing timing_;
    Button grasp_, save_;
    // The output test of test_outputs: shown instead of Running's outputs until the tool leaves Running.
    bool output_test_ = false;
    uint8_t test_led_ = colour::off, test_relays_ = 0;
    uint32_t now_ = 0;
    uint32_t entered_at_ = 0;  // when the current state began
    uint32_t last_heard_ = 0, last_sent_ = 0;
    bool heard_anything_ = false;

    // Incoming: the last reliable seq accepted (0: none since reset).
    uint8_t last_accepted_seq_ = 0;
    // Outgoing: control messages (ack, nak) go first; reliable ones wait in a small ring, one in flight.
    static constexpr uint8_t queue_size = 6;
    handler_protocol::Message control_[queue_size];
    uint8_t control_count_ = 0;
    handler_protocol::Message reliable_[queue_size];
    uint8_t reliable_head_ = 0, reliable_count_ = 0;
    uint8_t next_seq_ = 1;
    bool in_flight_ = false;
    uint32_t in_flight_sent_ = 0;
    uint8_t retries_ = 0;
};

}  // namespace handler_tool

#endif
