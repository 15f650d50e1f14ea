// The host's link layer against the tool's own logic, in process, over a simulated line that can lose or corrupt
// bytes: the handshake, a teaching round trip, refusals, retries through loss, and the loss and return of either side.
#include "grasp/tool_link/host_link.hpp"
#include "tool.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace grasp::tool_link;
namespace type = handler_protocol::type;
namespace st = handler_protocol::state;

class Line {
public:
    handler_tool::Tool tool;
    HostLink host;
    uint32_t now = 0;
    bool grasp = false, save = false;
    bool tool_powered = true, host_running = true;
    double corrupt_probability = 0;
    std::mt19937 noise{7};
    std::vector<ToolEvent> events;
    std::size_t checked = 0;

    // One millisecond of both sides.
    void step() {
        ++now;
        const Millis t{now};
        if (tool_powered) tool.tick(now, grasp, save);
        handler_protocol::Message m;
        while (tool_powered && tool.next_outgoing(m, now))
            carry(m, host_decoder, [&](const handler_protocol::Message& x) {
                if (host_running) host.receive(x, t);
            });
        while (host_running) {
            auto out = host.next_outgoing(t);
            if (!out) break;
            carry(*out, tool_decoder, [&](const handler_protocol::Message& x) {
                if (tool_powered) tool.receive(x, now);
            });
        }
        for (ToolEvent& e : host.take_events()) events.push_back(e);
    }
    void run(uint32_t ms) {
        for (uint32_t i = 0; i < ms; ++i) step();
    }
    // Runs until the host has seen an event of `kind` (and `state` for state reports) after the one the last call
    // found, at most `ms`.
    bool until(ToolEvent::Kind kind, int state = -1, uint32_t ms = 3000) {
        for (uint32_t i = 0; i <= ms; ++i) {
            for (; checked < events.size(); ++checked) {
                if (events[checked].kind == kind && (state < 0 || events[checked].state == state)) {
                    ++checked;
                    return true;
                }
            }
            step();
        }
        return false;
    }
    std::size_t count(ToolEvent::Kind kind) const {
        std::size_t n = 0;
        for (const auto& e : events) n += e.kind == kind;
        return n;
    }
    // Handshake, then start with `gripper`.
    bool start(uint8_t gripper) {
        host.connect(Millis{now});
        if (!until(ToolEvent::Kind::connected)) return false;
        host.send(type::start, {gripper});
        return until(ToolEvent::Kind::state_report, st::running);
    }
    void press_grasp() { press(grasp); }
    void press_save() { press(save); }

private:
    template <typename Deliver>
    void carry(const handler_protocol::Message& m, handler_protocol::Decoder& decoder, Deliver deliver) {
        uint8_t frame[handler_protocol::max_frame];
        const uint16_t length = handler_protocol::encode(m, frame, sizeof frame);
        std::uniform_real_distribution<double> u(0, 1);
        for (uint16_t i = 0; i < length; ++i) {
            uint8_t byte = frame[i];
            if (u(noise) < corrupt_probability) byte = static_cast<uint8_t>(byte ^ (1u << (noise() % 8)));
            handler_protocol::Message out;
            if (decoder.feed(byte, out) == handler_protocol::Decoder::complete) deliver(out);
        }
    }
    void press(bool& button) {
        button = true;
        run(60);
        button = false;
        run(60);
    }
    handler_protocol::Decoder host_decoder, tool_decoder;
};

TEST(HostLink, HandshakeLearnsTheFirmware) {
    Line line;
    line.host.connect(Millis{0});
    ASSERT_TRUE(line.until(ToolEvent::Kind::connected));
    EXPECT_TRUE(line.host.connected());
    EXPECT_EQ(line.host.firmware().version(), "1.0.0");
    EXPECT_EQ(line.host.firmware().capabilities, handler_tool::capabilities);
}

TEST(HostLink, ATeachingRoundTrip) {
    Line line;
    ASSERT_TRUE(line.start(1));
    line.press_grasp();
    line.press_save();
    ASSERT_TRUE(line.until(ToolEvent::Kind::save_request));
    line.host.send(type::save_result, {handler_protocol::result::success, handler_protocol::reason::none});
    ASSERT_TRUE(line.until(ToolEvent::Kind::state_report, st::success));
    EXPECT_EQ(line.tool.state(), st::success);
    EXPECT_TRUE(line.host.idle());
}

TEST(HostLink, ARefusalNamesTheMessageAndTheReason) {
    Line line;
    line.host.connect(Millis{0});
    ASSERT_TRUE(line.until(ToolEvent::Kind::connected));
    line.host.send(type::save_result, {handler_protocol::result::success, 0});
    ASSERT_TRUE(line.until(ToolEvent::Kind::refused));
    EXPECT_EQ(line.events.back().refused_type, type::save_result);
    EXPECT_EQ(line.events.back().refusal, handler_protocol::refusal::not_now);
    EXPECT_STREQ(refusal_name(line.events.back().refusal), "not now");
}

TEST(HostLink, EveryMessageArrivesOnceThroughACorruptingLine) {
    Line line;
    line.corrupt_probability = 0.02;  // about one frame in two is damaged
    ASSERT_TRUE(line.start(3));
    for (int round = 0; round < 5; ++round) {
        line.press_grasp();
        ASSERT_TRUE(line.until(ToolEvent::Kind::state_report, st::active_gripper)) << "round " << round;
        line.press_save();
        ASSERT_TRUE(line.until(ToolEvent::Kind::save_request)) << "round " << round;
        line.host.send(type::save_result, {handler_protocol::result::error, handler_protocol::reason::tool_moving});
        ASSERT_TRUE(line.until(ToolEvent::Kind::state_report, st::error)) << "round " << round;
        line.press_grasp();
        ASSERT_TRUE(line.until(ToolEvent::Kind::state_report, st::running)) << "round " << round;
    }
    EXPECT_EQ(line.count(ToolEvent::Kind::save_request), 5u) << "retried, never acted on twice";
    EXPECT_EQ(line.count(ToolEvent::Kind::link_lost), 0u);
}

TEST(HostLink, AToolThatGoesSilentIsLostThenFoundAgainByTheHandshake) {
    Line line;
    ASSERT_TRUE(line.start(1));
    line.tool_powered = false;  // cable pulled
    ASSERT_TRUE(line.until(ToolEvent::Kind::link_lost));
    EXPECT_FALSE(line.host.connected());
    EXPECT_NE(line.events.back().detail.find("nothing heard"), std::string::npos) << line.events.back().detail;
    line.run(3000);
    line.tool = handler_tool::Tool();  // replugged: a Nano restarts when its port opens
    line.tool_powered = true;
    ASSERT_TRUE(line.until(ToolEvent::Kind::connected)) << "hello is retried while the tool is away";
    line.host.send(type::get_state, {});
    ASSERT_TRUE(line.until(ToolEvent::Kind::state_report, st::waiting_server));
}

TEST(HostLink, TheToolShowsALostHostAndCarriesOnWhenItReturns) {
    Line line;
    ASSERT_TRUE(line.start(1));
    line.press_grasp();
    ASSERT_TRUE(line.until(ToolEvent::Kind::state_report, st::active_gripper));
    line.host_running = false;
    line.run(1500);
    EXPECT_EQ(line.tool.state(), st::host_lost);
    line.host_running = true;
    line.host.connect(Millis{line.now});
    ASSERT_TRUE(line.until(ToolEvent::Kind::state_report, st::active_gripper)) << "the state the operator left";
    ASSERT_TRUE(line.until(ToolEvent::Kind::connected));
    EXPECT_TRUE(line.tool.outputs(line.now).two_finger_relay);
}

}  // namespace
