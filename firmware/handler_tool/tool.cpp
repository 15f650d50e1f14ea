#include "tool.hpp"

namespace handler_tool {

namespace state = handler_protocol::state;
namespace type = handler_protocol::type;

bool Button::update(bool raw_pressed, uint32_t now, uint16_t debounce_ms) {
    if (raw_pressed != candidate_) {
        candidate_ = raw_pressed;
        candidate_since_ = now;
    }
    if (candidate_ != stable_ && now - candidate_since_ >= debounce_ms) {
        stable_ = candidate_;
        stable_since_ = now;
        return stable_;
    }
    return false;
}

void Tool::enter(uint8_t next) {
    if (next == state_) return;
    state_ = next;
    entered_at_ = now_;
    output_test_ = false;
    if (next == state::waiting_server) gripper_type_ = 0;
    report_state();
}

void Tool::report_state() {
    const Outputs o = outputs(now_);
    const uint8_t payload[3] = {state_, gripper_type_,
                                static_cast<uint8_t>((o.two_finger_relay || o.suction_relay ? 1 : 0) |
                                                     (o.save_request ? 2 : 0) | (o.remove_request ? 4 : 0))};
    send_reliable(type::state_report, payload, 3);
}

void Tool::send_control(uint8_t kind, const uint8_t* payload, uint8_t length) {
    if (control_count_ == queue_size) return;  // the host retries whatever this would have answered
    handler_protocol::Message& m = control_[control_count_++];
    m.type = kind;
    m.seq = handler_protocol::unsequenced;
    m.length = length;
    for (uint8_t i = 0; i < length; ++i) m.payload[i] = payload[i];
}

void Tool::send_reliable(uint8_t kind, const uint8_t* payload, uint8_t length) {
    if (reliable_count_ == queue_size) {  // full: the oldest waiting report is dropped, the newest state matters
        reliable_head_ = static_cast<uint8_t>((reliable_head_ + 1) % queue_size);
        --reliable_count_;
        in_flight_ = false;
    }
    handler_protocol::Message& m = reliable_[(reliable_head_ + reliable_count_) % queue_size];
    m.type = kind;
    m.seq = next_seq_;
    next_seq_ = next_seq_ == 255 ? 1 : static_cast<uint8_t>(next_seq_ + 1);
    m.length = length;
    for (uint8_t i = 0; i < length; ++i) m.payload[i] = payload[i];
    ++reliable_count_;
}

bool Tool::next_outgoing(handler_protocol::Message& out, uint32_t now) {
    now_ = now;
    if (control_count_ > 0) {
        out = control_[0];
        for (uint8_t i = 1; i < control_count_; ++i) control_[i - 1] = control_[i];
        --control_count_;
        last_sent_ = now;
        return true;
    }
    if (reliable_count_ > 0 && state_ != state::host_lost) {
        if (!in_flight_ || now - in_flight_sent_ >= handler_protocol::timing::retry_ms) {
            if (in_flight_ && ++retries_ > handler_protocol::timing::max_retries) {
                lose_link();
                return false;
            }
            if (!in_flight_) retries_ = 0;
            in_flight_ = true;
            in_flight_sent_ = now;
            out = reliable_[reliable_head_];
            last_sent_ = now;
            return true;
        }
    }
    if (heard_anything_ && state_ != state::host_lost && now - last_heard_ >= timing_.heartbeat_timeout_ms) {
        lose_link();
        return false;
    }
    if (now - last_sent_ >= handler_protocol::timing::heartbeat_ms) {
        out = handler_protocol::Message();
        out.type = type::heartbeat;
        last_sent_ = now;
        return true;
    }
    return false;
}

void Tool::lose_link() {
    state_before_loss_ = state_;
    state_ = state::host_lost;  // not reported: nobody is listening
    in_flight_ = false;
}

void Tool::tick(uint32_t now, bool grasp_raw, bool save_raw) {
    now_ = now;
    const bool grasp_pressed = grasp_.update(grasp_raw, now, timing_.debounce_ms);
    const bool save_pressed = save_.update(save_raw, now, timing_.debounce_ms);
    switch (state_) {
    case state::running:
        if (grasp_pressed) enter(state::active_gripper);
        break;
    case state::active_gripper:
        if (grasp_pressed) {
            enter(state::running);
        } else if (save_pressed) {
            enter(state::saving);
            send_reliable(type::save_request, nullptr, 0);
        }
        break;
    case state::success:
        if (grasp_pressed) {
            enter(state::running);
        } else if (save_.pressed() && save_.pressed_since() >= entered_at_ &&
                   now - save_.pressed_since() >= timing_.hold_ms) {  // a hold that began here, not the save press
            enter(state::cancelling);
            send_reliable(type::cancel_request, nullptr, 0);
        }
        break;
    case state::error:
        if (grasp_pressed) enter(state::running);
        break;
    default:  // Waiting server, Saving, Cancelling and Host lost enable no button
        break;
    }
}

void Tool::refuse(const handler_protocol::Message& message, uint8_t refusal) {
    const uint8_t payload[2] = {message.seq, refusal};
    send_control(type::nak, payload, 2);
}

void Tool::receive(const handler_protocol::Message& message, uint32_t now) {
    now_ = now;
    last_heard_ = now;
    heard_anything_ = true;
    if (state_ == state::host_lost) {  // the host is back: carry on where the operator was, and say so
        state_ = state_before_loss_;
        in_flight_ = false;
        report_state();
    }
    if (message.type == type::heartbeat) return;
    if (message.type == type::ack || message.type == type::nak) {
        if (in_flight_ && message.length >= 1 && message.payload[0] == reliable_[reliable_head_].seq) {
            in_flight_ = false;
            reliable_head_ = static_cast<uint8_t>((reliable_head_ + 1) % queue_size);
            --reliable_count_;
        }
        return;
    }
    if (message.seq == handler_protocol::unsequenced) {
        refuse(message, handler_protocol::refusal::bad_payload);
        return;
    }
    // A repeat of the last accepted message: its ack was lost. Acknowledge again, do not act again.
    if (message.seq == last_accepted_seq_ && message.type != type::reset && message.type != type::hello) {
        send_control(type::ack, &message.seq, 1);
        return;
    }
    handle(message);
}

void Tool::handle(const handler_protocol::Message& m) {
    auto accept = [&] {
        last_accepted_seq_ = m.seq;
        send_control(type::ack, &m.seq, 1);
    };
    switch (m.type) {
    case type::hello: {
        if (m.length != 1) return refuse(m, handler_protocol::refusal::bad_payload);
        if (m.payload[0] != handler_protocol::protocol_version)
            return refuse(m, handler_protocol::refusal::incompatible_version);
        accept();
        const uint8_t reply[6] = {handler_protocol::protocol_version,
                                  firmware_major,
                                  firmware_minor,
                                  firmware_patch,
                                  static_cast<uint8_t>(capabilities & 0xFF),
                                  static_cast<uint8_t>(capabilities >> 8)};
        send_reliable(type::hello_reply, reply, 6);
        return;
    }
    case type::reset:
        accept();
        enter(state::waiting_server);
        return;
    case type::get_state:
        accept();
        report_state();
        return;
    case type::configure: {
        if (m.length != handler_protocol::configuration_size) return refuse(m, handler_protocol::refusal::bad_payload);
        const handler_protocol::Configuration wanted = handler_protocol::decode_configuration(m.payload);
        if (!handler_protocol::configuration_in_limits(wanted)) {
            return refuse(m, handler_protocol::refusal::bad_payload);
        }
        const auto keep_or_take = [](uint16_t& field, uint16_t value) {
            if (value != 0) field = value;
        };
        keep_or_take(timing_.hold_ms, wanted.hold_ms);
        keep_or_take(timing_.slow_blink_ms, wanted.slow_blink_ms);
        keep_or_take(timing_.fast_blink_ms, wanted.fast_blink_ms);
        keep_or_take(timing_.heartbeat_timeout_ms, wanted.heartbeat_timeout_ms);
        keep_or_take(timing_.debounce_ms, wanted.debounce_ms);
        accept();
        return;
    }
    case type::start:
        if (m.length != 1 || m.payload[0] == 0 || m.payload[0] > 3)
            return refuse(m, handler_protocol::refusal::bad_payload);
        if (state_ != state::waiting_server) return refuse(m, handler_protocol::refusal::not_now);
        accept();
        gripper_type_ = m.payload[0];
        enter(state::running);
        return;
    case type::save_result:
        if (m.length != 2 || m.payload[0] > handler_protocol::result::error)
            return refuse(m, handler_protocol::refusal::bad_payload);
        if (state_ != state::saving) return refuse(m, handler_protocol::refusal::not_now);
        accept();
        enter(m.payload[0] == handler_protocol::result::success ? state::success : state::error);
        return;
    case type::cancel_result:
        if (m.length != 2 || m.payload[0] > handler_protocol::result::error)
            return refuse(m, handler_protocol::refusal::bad_payload);
        if (state_ != state::cancelling) return refuse(m, handler_protocol::refusal::not_now);
        accept();
        // Cancelled: the grasp is gone and the part still held, so the operator may save again. Not cancelled:
        // the saved grasp stands.
        enter(m.payload[0] == handler_protocol::result::success ? state::active_gripper : state::success);
        return;
    case type::test_outputs:
        // The output test needs the tool idle, so that no part is held when a relay is switched.
        if (m.length != 2 || m.payload[0] > colour::white || m.payload[1] > 3) {
            return refuse(m, handler_protocol::refusal::bad_payload);
        }
        if (state_ != state::running) return refuse(m, handler_protocol::refusal::not_now);
        accept();
        output_test_ = true;
        test_led_ = m.payload[0];
        test_relays_ = m.payload[1];
        return;
    default:
        refuse(m, handler_protocol::refusal::unknown_type);
        return;
    }
}

Outputs Tool::outputs(uint32_t now) const {
    auto blink = [&](uint8_t lit, uint16_t half_period) { return (now / half_period) % 2 == 0 ? lit : colour::off; };
    Outputs o;
    bool holding = false;
    switch (state_) {
    case state::waiting_server:
        o.led = blink(colour::yellow, timing_.slow_blink_ms);
        break;
    case state::running:
        o.led = colour::white;
        break;
    case state::active_gripper:
        o.led = colour::cyan;
        holding = true;
        break;
    case state::saving:
        o.led = blink(colour::blue, timing_.slow_blink_ms);
        holding = true;
        o.save_request = true;
        break;
    case state::success:
        o.led = colour::green;
        holding = true;
        break;
    case state::cancelling:
        o.led = blink(colour::green, timing_.fast_blink_ms);
        holding = true;
        o.remove_request = true;
        break;
    case state::error:
        o.led = blink(colour::red, timing_.slow_blink_ms);
        holding = true;
        break;
    case state::host_lost:  // relays keep what they held, so a part in the gripper is not dropped
        o.led = blink(colour::magenta, timing_.fast_blink_ms);
        holding = state_before_loss_ != state::waiting_server && state_before_loss_ != state::running;
        break;
    default:
        break;
    }
    o.two_finger_relay = holding && (gripper_type_ == 1 || gripper_type_ == 2);
    o.suction_relay = holding && gripper_type_ == 3;
    if (output_test_) {
        o.led = test_led_;
        o.two_finger_relay = (test_relays_ & 1) != 0;
        o.suction_relay = (test_relays_ & 2) != 0;
    }
    return o;
}

}  // namespace handler_tool
