// The handler tool's logic on the host (the same sources the firmware compiles): Table 4.1 row by row, every
// transition, reset from every state, ignored inputs, debounce and hold timing, the link layer and a lost host.
#include "tool.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace handler_tool;

namespace st = handler_protocol::state;

namespace {

// Drives a Tool the way the firmware's main loop does, with a scripted host that acknowledges what it receives.
class Rig {
public:
    uint32_t now = 1000;
    Tool tool;
    std::vector<handler_protocol::Message> sent;  // by the tool, in order (acks from the host are not recorded here)
    bool host_acks = true;
    bool host_alive = true;  // the host sends a heartbeat every 200 ms
    uint8_t host_seq = 1;

    void run(uint32_t ms, bool grasp = false, bool save = false) {
        for (uint32_t i = 0; i < ms; ++i) {
            ++now;
            if (host_alive && now % 200 == 0) host(handler_protocol::type::heartbeat, {}, 0);
            tool.tick(now, grasp, save);
            drain();
        }
    }
    void press(bool grasp_button, uint32_t ms = 60) {  // press, hold, release
        run(ms, grasp_button, !grasp_button);
        run(60);
    }
    void drain() {
        handler_protocol::Message m;
        while (tool.next_outgoing(m, now)) {
            sent.push_back(m);
            if (host_acks && m.seq != handler_protocol::unsequenced) {
                handler_protocol::Message ack;
                ack.type = handler_protocol::type::ack;
                ack.length = 1;
                ack.payload[0] = m.seq;
                tool.receive(ack, now);
            }
        }
    }
    handler_protocol::Message host(uint8_t kind, std::vector<uint8_t> payload = {}, int seq = -1) {
        handler_protocol::Message m;
        m.type = kind;
        m.seq = seq < 0 ? host_seq++ : static_cast<uint8_t>(seq);
        m.length = static_cast<uint8_t>(payload.size());
        for (std::size_t i = 0; i < payload.size(); ++i) m.payload[i] = payload[i];
        tool.receive(m, now);
        drain();
        return m;
    }
    std::size_t count(uint8_t kind) const {
        std::size_t n = 0;
        for (const auto& m : sent) n += m.type == kind;
        return n;
    }
    const handler_protocol::Message* last(uint8_t kind) const {
        for (auto it = sent.rbegin(); it != sent.rend(); ++it) {
            if (it->type == kind) return &*it;
        }
        return nullptr;
    }
    // Waiting server -> Running -> Active gripper -> Saving, with gripper type `gripper`.
    void to_saving(uint8_t gripper = 1) {
        host(handler_protocol::type::start, {gripper});
        press(true);
        press(false);
    }
};

TEST(Tool, TableFourOneRowByRow) {
    Rig b;
    struct Row {
        uint8_t state;
        uint8_t led;  // when lit
        bool blinks, relay, save_request, remove_request;
    };
    // (The Cancelling LED and Host lost are this project's choices; docs/protocol/handler-tool.md.)
    const Row rows[] = {{st::waiting_server, colour::yellow, true, false, false, false},
                        {st::running, colour::white, false, false, false, false},
                        {st::active_gripper, colour::cyan, false, true, false, false},
                        {st::saving, colour::blue, true, true, true, false},
                        {st::success, colour::green, false, true, false, false},
                        {st::cancelling, colour::green, true, true, false, true},
                        {st::error, colour::red, true, true, false, false}};
    auto check = [&](const Row& row) {
        ASSERT_EQ(b.tool.state(), row.state);
        bool lit = false, dark = false;
        for (uint32_t t = 0; t < 2000; t += 10) {
            const Outputs o = b.tool.outputs(b.now + t);
            if (o.led == row.led) lit = true;
            if (o.led == colour::off) dark = true;
            EXPECT_TRUE(o.led == row.led || (row.blinks && o.led == colour::off)) << int(row.state);
            EXPECT_EQ(o.two_finger_relay, row.relay) << int(row.state);
            EXPECT_FALSE(o.suction_relay);
            EXPECT_EQ(o.save_request, row.save_request) << int(row.state);
            EXPECT_EQ(o.remove_request, row.remove_request) << int(row.state);
        }
        EXPECT_TRUE(lit);
        EXPECT_EQ(dark, row.blinks) << int(row.state);
    };
    check(rows[0]);
    b.host(handler_protocol::type::start, {1});
    check(rows[1]);
    b.press(true);
    check(rows[2]);
    b.press(false);
    check(rows[3]);
    EXPECT_EQ(b.count(handler_protocol::type::save_request), 1u);
    b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0});
    check(rows[4]);
    b.run(1100, false, true);  // save held past hold_ms
    check(rows[5]);
    EXPECT_EQ(b.count(handler_protocol::type::cancel_request), 1u);
    b.run(100);
    b.host(handler_protocol::type::cancel_result, {handler_protocol::result::success, 0});
    EXPECT_EQ(b.tool.state(), st::active_gripper) << "cancelled: the part is still held, save again";
    b.press(false);
    b.host(handler_protocol::type::save_result,
           {handler_protocol::result::error, handler_protocol::reason::tool_moving});
    check(rows[6]);
    b.press(true);
    EXPECT_EQ(b.tool.state(), st::running) << "grasp releases from Error";
}

TEST(Tool, TheGripperTypeChoosesTheRelay) {
    Rig b;
    b.host(handler_protocol::type::start, {3});
    b.press(true);
    const Outputs o = b.tool.outputs(b.now);
    EXPECT_TRUE(o.suction_relay);
    EXPECT_FALSE(o.two_finger_relay);
}

TEST(Tool, EveryTransitionOfTheMachine) {
    Rig b;
    b.host(handler_protocol::type::start, {1});
    b.press(true);
    b.press(true);
    EXPECT_EQ(b.tool.state(), st::running) << "Active gripper --grasp--> Running (release)";
    b.to_saving(1);  // start is refused now (not waiting), the buttons still lead to Saving
    EXPECT_EQ(b.tool.state(), st::saving);
    b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0});
    b.press(true);
    EXPECT_EQ(b.tool.state(), st::running) << "Success --grasp--> Running";
    b.press(true);
    b.press(false);
    b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0});
    b.run(1100, false, true);
    b.run(60);
    b.host(handler_protocol::type::cancel_result,
           {handler_protocol::result::error, handler_protocol::reason::storage_failed});
    EXPECT_EQ(b.tool.state(), st::success) << "cancel refused: the grasp stands";
}

TEST(Tool, ResetReturnsEveryStateToWaitingServer) {
    for (uint8_t target = st::waiting_server; target <= st::error; ++target) {
        Rig b;
        if (target >= st::running) b.host(handler_protocol::type::start, {1});
        if (target >= st::active_gripper) b.press(true);
        if (target >= st::saving) b.press(false);
        if (target == st::success || target == st::cancelling)
            b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0});
        if (target == st::cancelling) b.run(1100, false, true);
        if (target == st::error) b.host(handler_protocol::type::save_result, {handler_protocol::result::error, 1});
        ASSERT_EQ(b.tool.state(), target);
        b.host(handler_protocol::type::reset);
        EXPECT_EQ(b.tool.state(), st::waiting_server) << "from state " << int(target);
        EXPECT_FALSE(b.tool.outputs(b.now).two_finger_relay);
        EXPECT_EQ(b.tool.gripper_type(), 0);
    }
}

TEST(Tool, InputsAStateDoesNotEnableAreIgnored) {
    Rig b;
    b.press(true);
    b.press(false);
    EXPECT_EQ(b.tool.state(), st::waiting_server) << "buttons do nothing before start";
    b.host(handler_protocol::type::start, {1});
    b.press(false);
    EXPECT_EQ(b.tool.state(), st::running) << "save does nothing in Running";
    EXPECT_EQ(b.count(handler_protocol::type::save_request), 0u);
    b.press(true);
    b.press(false);
    b.press(true);
    b.press(false);
    EXPECT_EQ(b.tool.state(), st::saving) << "no button leaves Saving";
    EXPECT_EQ(b.count(handler_protocol::type::save_request), 1u);
    b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0});
    b.press(false, 300);  // a short save press in Success is not a hold
    EXPECT_EQ(b.tool.state(), st::success);
}

TEST(Tool, ButtonsAreDebouncedAndHoldIsTimed) {
    Rig b;
    b.host(handler_protocol::type::start, {1});
    for (int bounce = 0; bounce < 10; ++bounce) {  // contact bounce: 5 ms on, 5 ms off, never stable for 20 ms
        b.run(5, true);
        b.run(5, false);
    }
    EXPECT_EQ(b.tool.state(), st::running);
    b.run(25, true);
    EXPECT_EQ(b.tool.state(), st::active_gripper) << "pressed after 20 ms stable";
    b.run(60);
    b.press(false);
    b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0});
    b.run(900, false, true);
    EXPECT_EQ(b.tool.state(), st::success) << "held 900 ms < 1000 ms";
    b.run(200, false, true);
    EXPECT_EQ(b.tool.state(), st::cancelling);
    // The hold duration is configurable.
    Rig c;
    c.host(handler_protocol::type::configure, {0xF4, 0x01, 0, 0, 0, 0, 0, 0, 0, 0});  // hold 500 ms, the rest unchanged
    EXPECT_EQ(c.tool.timing().hold_ms, 500);
    EXPECT_EQ(c.tool.timing().slow_blink_ms, 500);
}

// A loss timeout under two host heartbeats dropped a live link four times a second; a 60 s debounce made the buttons
// dead. Both are refused whole, and the tool keeps its timings.
TEST(Tool, TimingsOutsideTheProtocolsLimitsAreRefusedWhole) {
    Rig c;
    c.host(handler_protocol::type::configure, {0xF4, 0x01, 0, 0, 0, 0, 100, 0, 0, 0});  // hold 500, loss after 100
    ASSERT_TRUE(c.last(handler_protocol::type::nak));
    EXPECT_EQ(c.last(handler_protocol::type::nak)->payload[1], handler_protocol::refusal::bad_payload);
    EXPECT_EQ(c.tool.timing().hold_ms, 1000) << "nothing of a refused configuration is taken";
    Rig d;
    d.host(handler_protocol::type::configure, {0, 0, 0, 0, 0, 0, 0, 0, 0x60, 0xEA});  // debounce 60000 ms
    ASSERT_TRUE(d.last(handler_protocol::type::nak));
    EXPECT_EQ(d.tool.timing().debounce_ms, 20);
    Rig e;
    e.host(handler_protocol::type::configure, {0, 0, 0, 0, 0, 0, 0xF4, 0x01, 200, 0});  // loss 500, debounce 200
    EXPECT_FALSE(e.last(handler_protocol::type::nak));
    EXPECT_EQ(e.tool.timing().heartbeat_timeout_ms, 500);
    EXPECT_EQ(e.tool.timing().debounce_ms, 200);
}

TEST(Tool, ASaveHeldThroughTheSuccessIsNotACancel) {
    Rig b;
    b.host(handler_protocol::type::start, {1});
    b.press(true);
    b.run(40, false, true);  // save pressed, and kept down
    ASSERT_EQ(b.tool.state(), st::saving);
    b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0});
    b.run(1500, false, true);
    EXPECT_EQ(b.tool.state(), st::success) << "the hold began before Success: it is the save press, not a cancel";
    b.run(60);
    b.run(1100, false, true);
    EXPECT_EQ(b.tool.state(), st::cancelling) << "a new hold in Success cancels";
}

TEST(Tool, TheHandshakeReportsVersionsAndRefusesAnotherProtocol) {
    Rig b;
    b.host(handler_protocol::type::hello, {handler_protocol::protocol_version});
    const handler_protocol::Message* reply = b.last(handler_protocol::type::hello_reply);
    ASSERT_NE(reply, nullptr);
    EXPECT_EQ(reply->payload[0], handler_protocol::protocol_version);
    EXPECT_EQ(reply->payload[1], firmware_major);
    EXPECT_EQ(handler_protocol::get_u16(reply->payload + 4), capabilities);
    b.host(handler_protocol::type::hello, {9});
    const handler_protocol::Message* nak = b.last(handler_protocol::type::nak);
    ASSERT_NE(nak, nullptr);
    EXPECT_EQ(nak->payload[1], handler_protocol::refusal::incompatible_version);
}

TEST(Tool, ProtocolErrorsAreRefusedWithAReason) {
    Rig b;
    b.host(handler_protocol::type::start, {9});
    EXPECT_EQ(b.last(handler_protocol::type::nak)->payload[1], handler_protocol::refusal::bad_payload);
    b.host(handler_protocol::type::save_result, {0, 0});
    EXPECT_EQ(b.last(handler_protocol::type::nak)->payload[1], handler_protocol::refusal::not_now)
        << "no save is pending";
    b.host(0x55);
    EXPECT_EQ(b.last(handler_protocol::type::nak)->payload[1], handler_protocol::refusal::unknown_type);
    EXPECT_EQ(b.tool.state(), st::waiting_server);
}

TEST(Tool, TheOutputTestDrivesTheOutputsWhileRunningAndEndsWhenTheStateChanges) {
    Rig b;
    b.host(handler_protocol::type::test_outputs, {colour::red, 1});
    EXPECT_EQ(b.last(handler_protocol::type::nak)->payload[1], handler_protocol::refusal::not_now)
        << "not before start";
    b.host(handler_protocol::type::start, {1});
    b.host(handler_protocol::type::test_outputs, {colour::blue, 3});
    ASSERT_EQ(b.last(handler_protocol::type::ack)->payload[0], b.host_seq - 1);
    Outputs o = b.tool.outputs(b.now);
    EXPECT_EQ(o.led, colour::blue);
    EXPECT_TRUE(o.two_finger_relay);
    EXPECT_TRUE(o.suction_relay) << "the output test may switch either relay whatever the gripper type";
    b.host(handler_protocol::type::test_outputs, {colour::off, 2});
    o = b.tool.outputs(b.now);
    EXPECT_EQ(o.led, colour::off);
    EXPECT_FALSE(o.two_finger_relay);
    EXPECT_TRUE(o.suction_relay);
    const std::size_t naks = b.count(handler_protocol::type::nak);
    b.host(handler_protocol::type::test_outputs, {8, 0});
    b.host(handler_protocol::type::test_outputs, {colour::red, 4});
    EXPECT_EQ(b.count(handler_protocol::type::nak), naks + 2) << "colours 0..7 and relay masks 0..3 only";
    b.press(true);
    ASSERT_EQ(b.tool.state(), st::active_gripper);
    o = b.tool.outputs(b.now);
    EXPECT_EQ(o.led, colour::cyan) << "leaving Running ends the output test";
    EXPECT_FALSE(o.suction_relay);
    EXPECT_TRUE(o.two_finger_relay);
}

TEST(Tool, ARepeatedMessageIsAcknowledgedAgainButActedOnOnce) {
    Rig b;
    b.host(handler_protocol::type::start, {1}, 7);
    b.press(true);
    b.press(false);
    const handler_protocol::Message result =
        b.host(handler_protocol::type::save_result, {handler_protocol::result::success, 0}, 8);
    ASSERT_EQ(b.tool.state(), st::success);
    b.press(true);  // back to Running
    const std::size_t acks = b.count(handler_protocol::type::ack);
    b.tool.receive(result, b.now);  // the host did not get our ack and sends seq 8 again
    b.drain();
    EXPECT_EQ(b.count(handler_protocol::type::ack), acks + 1);
    EXPECT_EQ(b.tool.state(), st::running) << "not applied twice";
}

TEST(Tool, UnacknowledgedMessagesAreRetriedThenTheHostIsLost) {
    Rig b;
    b.host(handler_protocol::type::start, {1});
    b.host_acks = false;
    b.host_alive = false;
    b.press(true);
    b.run(800);
    const std::size_t reports = b.count(handler_protocol::type::state_report);
    EXPECT_EQ(reports, 2u + handler_protocol::timing::max_retries)
        << "the first report (acked), then Active gripper sent 1 + 5 times";
    EXPECT_EQ(b.tool.state(), st::host_lost);
    EXPECT_TRUE(b.tool.outputs(b.now).two_finger_relay) << "a held part is not dropped";
    // The host comes back: the tool returns to where the operator was and reports it.
    b.host_acks = true;
    b.host_alive = true;
    b.host(handler_protocol::type::heartbeat, {}, 0);
    EXPECT_EQ(b.tool.state(), st::active_gripper);
    EXPECT_EQ(b.last(handler_protocol::type::state_report)->payload[0], st::active_gripper);
}

TEST(Tool, ASilentHostIsLostAfterTheHeartbeatTimeoutAndHeartbeatsFlowWhenIdle) {
    Rig b;
    b.host(handler_protocol::type::start, {1});
    b.run(3000);
    EXPECT_EQ(b.tool.state(), st::running) << "heartbeats keep the link";
    const std::size_t beats = b.count(handler_protocol::type::heartbeat);
    EXPECT_GE(beats, 10u) << "the tool sends heartbeats every 250 ms when idle";
    b.host_alive = false;
    b.run(1100);
    EXPECT_EQ(b.tool.state(), st::host_lost);
    bool magenta = false;
    for (uint32_t t = 0; t < 400; t += 10) magenta = magenta || b.tool.outputs(b.now + t).led == colour::magenta;
    EXPECT_TRUE(magenta) << "the operator sees the lost host";
}

}  // namespace
