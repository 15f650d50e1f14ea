#include "grasp/tool_link/host_link.hpp"

#include <utility>

namespace grasp::tool_link {

namespace type = handler_protocol::type;

std::string FirmwareInfo::version() const {
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

const char* state_name(uint8_t state) {
    static const char* const names[] = {"waiting server", "running",    "active gripper", "saving",
                                        "success",        "cancelling", "error",          "host lost"};
    return state < 8 ? names[state] : "unknown state";
}

const char* reason_name(uint8_t reason) {
    static const char* const names[] = {"none",           "tracker silent",    "object not found", "tool moving",
                                        "storage failed", "nothing to cancel", "internal error"};
    return reason < 7 ? names[reason] : "unknown reason";
}

const char* refusal_name(uint8_t refusal) {
    static const char* const names[] = {"", "unknown type", "bad payload", "not now", "incompatible version"};
    return refusal >= 1 && refusal <= 4 ? names[refusal] : "unknown refusal";
}

HostLink::HostLink(Timing timing) : timing_(timing) {}

void HostLink::connect(Millis now) {
    started_ = true;
    connected_ = false;
    last_accepted_seq_ = 0;
    queue_.clear();
    control_.clear();
    last_heard_ = now;
    last_hello_ = now;
    send(type::hello, {handler_protocol::protocol_version});
}

void HostLink::send(uint8_t kind, std::vector<uint8_t> payload) {
    Outgoing out;
    out.message.type = kind;
    out.message.seq = next_seq_;
    next_seq_ = next_seq_ == 255 ? 1 : static_cast<uint8_t>(next_seq_ + 1);
    out.message.length = static_cast<uint8_t>(
        payload.size() < handler_protocol::max_payload ? payload.size() : handler_protocol::max_payload);
    for (uint8_t i = 0; i < out.message.length; ++i) out.message.payload[i] = payload[i];
    queue_.push_back(out);
}

void HostLink::control(uint8_t kind, std::vector<uint8_t> payload) {
    handler_protocol::Message m;
    m.type = kind;
    m.length = static_cast<uint8_t>(payload.size());
    for (uint8_t i = 0; i < m.length; ++i) m.payload[i] = payload[i];
    control_.push_back(m);
}

void HostLink::lose(Millis now, std::string why) {
    if (connected_) {
        ToolEvent event(ToolEvent::Kind::link_lost);
        event.undelivered = queue_.size();
        event.detail = std::move(why);
        events_.push_back(event);
    }
    connected_ = false;
    queue_.clear();
    last_accepted_seq_ = 0;
    last_hello_ = now;
}

std::optional<handler_protocol::Message> HostLink::next_outgoing(Millis now) {
    if (!control_.empty()) {
        handler_protocol::Message m = control_.front();
        control_.pop_front();
        last_sent_ = now;
        return m;
    }
    if (!started_) return std::nullopt;
    if (connected_ && now - last_heard_ >= timing_.loss_timeout) {
        lose(now, "nothing heard from the tool for " + std::to_string(timing_.loss_timeout.count()) + " ms");
    }
    if (!connected_ && queue_.empty() && now - last_hello_ >= timing_.handshake_retry) {
        last_hello_ = now;
        send(type::hello, {handler_protocol::protocol_version});
    }
    if (!queue_.empty()) {
        Outgoing& front = queue_.front();
        if (!front.in_flight || now - front.sent >= timing_.retry) {
            if (front.in_flight && ++front.retries > timing_.max_retries) {
                lose(now, "message type " + std::to_string(front.message.type) + " unacknowledged after " +
                              std::to_string(timing_.max_retries) + " retries");
                return std::nullopt;
            }
            front.in_flight = true;
            front.sent = now;
            last_sent_ = now;
            return front.message;
        }
    }
    if (now - last_sent_ >= timing_.heartbeat) {
        last_sent_ = now;
        handler_protocol::Message beat;
        beat.type = type::heartbeat;
        return beat;
    }
    return std::nullopt;
}

void HostLink::receive(const handler_protocol::Message& m, Millis now) {
    last_heard_ = now;
    if (m.type == type::heartbeat) return;
    if (m.type == type::ack || m.type == type::nak) {
        if (!queue_.empty() && queue_.front().in_flight && m.length >= 1 &&
            m.payload[0] == queue_.front().message.seq) {
            if (m.type == type::nak) {
                ToolEvent event(ToolEvent::Kind::refused);
                event.refused_type = queue_.front().message.type;
                event.refusal = m.length >= 2 ? m.payload[1] : 0;
                events_.push_back(event);
            }
            queue_.pop_front();
        }
        return;
    }
    if (m.seq == handler_protocol::unsequenced) return;  // the tool sends nothing else unsequenced; a newer peer might
    // A repeat of the last accepted message: our ack was lost. Acknowledge again, do not act again. A hello_reply is
    // always taken, since the tool may have restarted and counts from 1 again.
    if (m.seq == last_accepted_seq_ && m.type != type::hello_reply) {
        control(type::ack, {m.seq});
        return;
    }
    accept_from_tool(m);
}

void HostLink::accept_from_tool(const handler_protocol::Message& m) {
    switch (m.type) {
    case type::hello_reply: {
        if (m.length != 6) {
            control(type::nak, {m.seq, handler_protocol::refusal::bad_payload});
            return;
        }
        firmware_ = {m.payload[0], m.payload[1], m.payload[2], m.payload[3], handler_protocol::get_u16(m.payload + 4)};
        connected_ = true;
        ToolEvent event(ToolEvent::Kind::connected);
        event.firmware = firmware_;
        events_.push_back(event);
        break;
    }
    case type::state_report: {
        if (m.length != 3) {
            control(type::nak, {m.seq, handler_protocol::refusal::bad_payload});
            return;
        }
        ToolEvent event(ToolEvent::Kind::state_report);
        event.state = m.payload[0];
        event.gripper_type = m.payload[1];
        event.outputs = m.payload[2];
        events_.push_back(event);
        break;
    }
    case type::save_request:
        events_.emplace_back(ToolEvent::Kind::save_request);
        break;
    case type::cancel_request:
        events_.emplace_back(ToolEvent::Kind::cancel_request);
        break;
    default:
        control(type::nak, {m.seq, handler_protocol::refusal::unknown_type});
        return;
    }
    last_accepted_seq_ = m.seq;
    control(type::ack, {m.seq});
}

std::vector<ToolEvent> HostLink::take_events() { return std::exchange(events_, {}); }

}  // namespace grasp::tool_link
