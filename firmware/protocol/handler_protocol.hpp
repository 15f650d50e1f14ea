// The host–tool protocol of the handler tool (docs/protocol/handler-tool.md): framing, checksum and the message
// catalogue, in portable C++14 with <stdint.h> only, so that the firmware (avr-g++, no standard library) and the
// host (g++) compile the same code. No allocation, no exceptions, no virtual functions.
#ifndef GRASP_HANDLER_PROTOCOL_HPP
#define GRASP_HANDLER_PROTOCOL_HPP

#include <stdint.h>

namespace handler_protocol {

constexpr uint8_t protocol_version = 1;

// Frame: 0x00, COBS(body), 0x00. Body: type, seq, length, payload[length], CRC-16/CCITT-FALSE (big-endian) of
// the bytes before it. The leading 0x00 ends whatever noise came before, so noise never costs the next frame.
constexpr uint8_t max_payload = 24;
constexpr uint8_t body_overhead = 5;                       // type, seq, length, two CRC bytes
constexpr uint8_t max_body = max_payload + body_overhead;  // 29
constexpr uint8_t max_frame = max_body + 3;                // COBS adds one byte (bodies < 254), two 0x00
constexpr uint8_t unsequenced = 0;                         // seq of messages that are not acknowledged

namespace type {
// Host -> tool.
constexpr uint8_t hello = 0x01;          // payload: protocol version
constexpr uint8_t start = 0x02;          // payload: gripper type (dataset registry number)
constexpr uint8_t reset = 0x03;          // no payload
constexpr uint8_t save_result = 0x04;    // payload: result, reason
constexpr uint8_t cancel_result = 0x05;  // payload: result, reason
constexpr uint8_t configure = 0x06;      // payload: five u16 (see Configuration)
constexpr uint8_t test_outputs = 0x07;   // payload: led colour, relays bit mask (output test; only when Running)
constexpr uint8_t get_state = 0x08;      // no payload; answered by state_report
// Tool -> host.
constexpr uint8_t hello_reply = 0x81;     // payload: protocol version, firmware major, minor, patch, capabilities (u16)
constexpr uint8_t state_report = 0x82;    // payload: state, gripper type, outputs bit mask
constexpr uint8_t save_request = 0x83;    // no payload
constexpr uint8_t cancel_request = 0x84;  // no payload
// Both ways.
constexpr uint8_t heartbeat = 0x7D;  // no payload, unsequenced
constexpr uint8_t ack = 0x7E;        // payload: the acknowledged seq; unsequenced
constexpr uint8_t nak = 0x7F;        // payload: the refused seq, reason; unsequenced
}  // namespace type

namespace result {
constexpr uint8_t success = 0;
constexpr uint8_t error = 1;
}  // namespace result

// Why a save (or cancel) failed, in save_result / cancel_result; shown to the operator as the Error state.
namespace reason {
constexpr uint8_t none = 0;
constexpr uint8_t tracker_silent = 1;
constexpr uint8_t object_not_found = 2;
constexpr uint8_t tool_moving = 3;
constexpr uint8_t storage_failed = 4;
constexpr uint8_t nothing_to_cancel = 5;
constexpr uint8_t internal = 6;
}  // namespace reason

// Why a message was refused, in nak.
namespace refusal {
constexpr uint8_t unknown_type = 1;
constexpr uint8_t bad_payload = 2;
constexpr uint8_t not_now = 3;  // not enabled in the current state
constexpr uint8_t incompatible_version = 4;
}  // namespace refusal

// The tool's states (state_report), as in docs/domain.md §5.
namespace state {
constexpr uint8_t waiting_server = 0;
constexpr uint8_t running = 1;
constexpr uint8_t active_gripper = 2;
constexpr uint8_t saving = 3;
constexpr uint8_t success = 4;
constexpr uint8_t cancelling = 5;
constexpr uint8_t error = 6;
constexpr uint8_t host_lost = 7;
}  // namespace state

struct Message {
    uint8_t type = 0;
    uint8_t seq = unsequenced;
    uint8_t length = 0;
    uint8_t payload[max_payload] = {};
};

// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor): "123456789" -> 0x29B1.
uint16_t crc16(const uint8_t* data, uint16_t length);

// Writes `message` as one frame (between two 0x00) into `out`; returns the bytes written, or 0 when the message is
// invalid (payload too long) or `capacity` is too small (max_frame always suffices).
uint16_t encode(const Message& message, uint8_t* out, uint16_t capacity);

// Reassembles frames from a byte stream that may start mid-frame, lose bytes or carry noise: a frame is only
// accepted whole, with a good checksum; anything else is dropped at the next 0x00.
class Decoder {
public:
    enum Status : uint8_t {
        incomplete = 0,    // feed more bytes
        complete = 1,      // `out` holds a message
        bad_frame = 2,     // COBS error, too long or too short: dropped
        bad_checksum = 3,  // dropped
        bad_length = 4,    // the length byte disagrees with the frame: dropped
    };

    Status feed(uint8_t byte, Message& out);
    uint32_t dropped() const { return dropped_; }

private:
    Status finish(Message& out);

    uint8_t buffer_[max_frame] = {};
    uint8_t size_ = 0;
    bool overflow_ = false;
    uint32_t dropped_ = 0;
};

// Little-endian u16 fields in payloads.
inline void put_u16(uint8_t* at, uint16_t value) {
    at[0] = static_cast<uint8_t>(value & 0xFF);
    at[1] = static_cast<uint8_t>(value >> 8);
}
inline uint16_t get_u16(const uint8_t* at) { return static_cast<uint16_t>(at[0] | (at[1] << 8)); }

// The link layer's timing, the same at both ends (docs/protocol/handler-tool.md §2 and §3).
namespace timing {
constexpr uint16_t retry_ms = 100;          // an unacknowledged message is sent again after this
constexpr uint8_t max_retries = 5;          // then the link is taken as lost
constexpr uint16_t heartbeat_ms = 250;      // a heartbeat goes out when nothing else has for this long
constexpr uint16_t loss_timeout_ms = 1000;  // nothing heard for this long: the link is lost (the tool's default)
}  // namespace timing

// configure's payload (§6): five u16 in milliseconds; 0 keeps the tool's current value.
struct Configuration {
    uint16_t hold_ms = 0;        // save held this long in Success requests a cancel
    uint16_t slow_blink_ms = 0;  // half-periods of the LED's blinks
    uint16_t fast_blink_ms = 0;
    uint16_t heartbeat_timeout_ms = 0;  // the tool's loss timeout
    uint16_t debounce_ms = 0;
};
constexpr uint8_t configuration_size = 10;

// What each field may be set to (0 keeps the current value), the same at both ends: the tool refuses the rest as a
// bad payload, graspd before sending. The loss timeout is at least two of the host's heartbeat periods, or the tool
// drops a link that is alive (100 ms made it drop and rejoin four times a second); a debounce longer than
// max_debounce_ms makes a press that is held for a moment no press at all (60 s made the buttons dead).
constexpr uint16_t max_timing_ms = 60000;
constexpr uint16_t min_heartbeat_timeout_ms = 2 * timing::heartbeat_ms;
constexpr uint16_t max_debounce_ms = 200;
struct ConfigurationField {
    uint16_t Configuration::*field;
    uint16_t min_ms, max_ms;
};
constexpr ConfigurationField configuration_fields[] = {
    {&Configuration::hold_ms, 1, max_timing_ms},
    {&Configuration::slow_blink_ms, 1, max_timing_ms},
    {&Configuration::fast_blink_ms, 1, max_timing_ms},
    {&Configuration::heartbeat_timeout_ms, min_heartbeat_timeout_ms, max_timing_ms},
    {&Configuration::debounce_ms, 1, max_debounce_ms}};
#ifndef __AVR__  // the names are the host's (graspd's API); on the tool they would take RAM, where AVR keeps strings
constexpr const char* configuration_field_names[] = {"hold_ms", "slow_blink_ms", "fast_blink_ms",
                                                     "heartbeat_timeout_ms", "debounce_ms"};
static_assert(sizeof configuration_field_names / sizeof *configuration_field_names ==
                  sizeof configuration_fields / sizeof *configuration_fields,
              "a name for each field");
#endif

// Whether every field of `c` is 0 (kept) or within its limits.
inline bool configuration_in_limits(const Configuration& c) {
    for (const ConfigurationField& f : configuration_fields) {
        const uint16_t value = c.*(f.field);
        if (value != 0 && (value < f.min_ms || value > f.max_ms)) return false;
    }
    return true;
}

inline void encode_configuration(const Configuration& configuration, uint8_t* payload) {
    put_u16(payload + 0, configuration.hold_ms);
    put_u16(payload + 2, configuration.slow_blink_ms);
    put_u16(payload + 4, configuration.fast_blink_ms);
    put_u16(payload + 6, configuration.heartbeat_timeout_ms);
    put_u16(payload + 8, configuration.debounce_ms);
}

inline Configuration decode_configuration(const uint8_t* payload) {
    Configuration configuration;
    configuration.hold_ms = get_u16(payload + 0);
    configuration.slow_blink_ms = get_u16(payload + 2);
    configuration.fast_blink_ms = get_u16(payload + 4);
    configuration.heartbeat_timeout_ms = get_u16(payload + 6);
    configuration.debounce_ms = get_u16(payload + 8);
    return configuration;
}

}  // namespace handler_protocol

#endif
