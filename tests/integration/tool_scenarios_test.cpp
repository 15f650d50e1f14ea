// End-to-end scenarios of the handler tool: the real firmware ELF in simavr, and the software twin, each behind a
// pty, driven by the host's own serial code (SerialTool: LibSerial, the shared codec, HostLink) while the buttons
// are pressed through the stand-in's console and the LED and relay pins are watched. A fresh stand-in per scenario.
#include "grasp/tool_link/serial_tool.hpp"
#include "tool_stand_in.hpp"
#include "tool.hpp"

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace {

using namespace grasp::tool_link;
using grasp::cell::OutputLevels;
using grasp::cell::ToolStandIn;
namespace pins = handler_tool::pins;
namespace colour = handler_tool::colour;
namespace type = handler_protocol::type;
namespace st = handler_protocol::state;
using std::chrono::milliseconds;

struct Backend {
    std::string name;
    std::vector<std::string> argv;
    std::string missing;  // why it cannot run here, if it cannot
};
void PrintTo(const Backend& backend, std::ostream* os) { *os << backend.name; }

Backend firmware_in_simavr() {
    const std::string elf = (grasp::harness::build_dir() / "firmware" / "handler_tool.elf").string();
    Backend b{"firmware_in_simavr",
              {grasp::harness::program("handler-tool-sim").string(), "--wait-go", "--realtime", elf},
              ""};
    if (!std::filesystem::exists(elf)) {
        b.missing = "no firmware ELF at " + elf + " (built with GRASP_BUILD_FIRMWARE=OFF?)";
    }
    return b;
}
Backend software_twin() {
    return {"software_twin", {grasp::harness::program("handler-tool-twin").string(), "--wait-go"}, ""};
}

// One session with a fresh stand-in: the host side pumps the link until what a step waits for has happened, and
// keeps a transcript of what the tool said and showed, to compare the firmware with its twin.
class Session {
public:
    explicit Session(const Backend& backend) :
        stand_in_(backend.argv), tool_(std::make_unique<SerialTool>(stand_in_.pty())) {
        tool_->open();
        stand_in_.go();
    }

    ~Session() {
        tool_.reset();
        const ToolStandIn::End end = stand_in_.stop();
        EXPECT_EQ(end.exit_code, 0) << "the stand-in did not end cleanly (under the sanitizers: see its report above)";
        EXPECT_EQ(end.exit_line.rfind("EXIT quit", 0), 0u) << end.exit_line;
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    ToolStandIn& stand_in() { return stand_in_; }
    // Presses a button for `ms` of the tool's time and keeps the link alive until it is let go, as an operator does
    // before the next press.
    void press(pins::Pin button, uint32_t ms = 60) {
        const std::size_t ended = stand_in_.pulses_ended();
        stand_in_.press(button, ms);
        const auto deadline = std::chrono::steady_clock::now() + milliseconds(ms + 5000);
        while (stand_in_.pulses_ended() == ended && std::chrono::steady_clock::now() < deadline) pump(milliseconds(5));
        pump(milliseconds(60));  // released for longer than the debounce time, so the next press is a new one
    }
    SerialTool& tool() { return *tool_; }
    std::vector<std::string>& transcript() { return transcript_; }

    // Pumps until the tool has sent an event of `kind` (with `state` for state reports) that no earlier wait took.
    ::testing::AssertionResult until(ToolEvent::Kind kind, int state = -1, milliseconds timeout = milliseconds(3000)) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        for (;;) {
            for (; checked_ < events_.size(); ++checked_) {
                const ToolEvent& e = events_[checked_];
                if (e.kind == kind && (state < 0 || e.state == state)) {
                    ++checked_;
                    return ::testing::AssertionSuccess();
                }
            }
            if (std::chrono::steady_clock::now() >= deadline) break;
            pump(milliseconds(20));
        }
        std::ostringstream said;
        for (const ToolEvent& e : events_) said << describe(e) << "; ";
        return ::testing::AssertionFailure()
               << "waited " << timeout.count() << " ms for " << describe(ToolEvent(kind))
               << (state >= 0 ? state_name(state) : "") << "; the tool said: " << said.str();
    }
    void pump(milliseconds budget) {
        tool_->pump(budget);
        for (ToolEvent& e : tool_->take_events()) {
            if (e.kind != ToolEvent::Kind::connected) transcript_.push_back(describe(e));
            events_.push_back(std::move(e));
        }
    }
    // Keeps the link alive while the outputs settle into `condition`.
    ::testing::AssertionResult outputs(const std::function<bool(const OutputLevels&)>& condition,
                                       const std::string& what, milliseconds timeout = milliseconds(3000)) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            if (condition(stand_in_.levels())) {
                transcript_.push_back("outputs: " + what);
                return ::testing::AssertionSuccess();
            }
            pump(milliseconds(10));
        }
        const OutputLevels l = stand_in_.levels();
        return ::testing::AssertionFailure()
               << "the outputs never showed " << what << "; now LED " << int(l.led) << ", two-finger relay "
               << l.two_finger_relay << ", suction relay " << l.suction_relay;
    }
    ::testing::AssertionResult led(uint8_t colour_bits, const std::string& what) {
        return outputs([=](const OutputLevels& l) { return l.led == colour_bits; }, what);
    }
    void reopen(milliseconds closed_for) {
        tool_->close();
        std::this_thread::sleep_for(closed_for);
        tool_ = std::make_unique<SerialTool>(stand_in_.pty());
        tool_->open();
    }
    // The cable pulled with the host's port closed, so that nobody holds the old pty: the kernel may hand its number
    // to the new one. Returns the old and the new name.
    std::pair<std::string, std::string> replug_while_closed() {
        const std::string old = stand_in_.pty();
        tool_->close();
        const std::string replugged = stand_in_.replug(std::chrono::seconds(5));
        tool_ = std::make_unique<SerialTool>(replugged);
        tool_->open();
        return {old, replugged};
    }

    static std::string describe(const ToolEvent& e) {
        switch (e.kind) {
        case ToolEvent::Kind::connected:
            return "connected " + e.firmware.version();
        case ToolEvent::Kind::state_report:
            return std::string("state ") + state_name(e.state) + " gripper " + std::to_string(e.gripper_type) +
                   " outputs " + std::to_string(e.outputs);
        case ToolEvent::Kind::save_request:
            return "save request";
        case ToolEvent::Kind::cancel_request:
            return "cancel request";
        case ToolEvent::Kind::refused:
            return "refused type " + std::to_string(e.refused_type) + ": " + refusal_name(e.refusal);
        case ToolEvent::Kind::link_lost:
            return "link lost (" + e.detail + ")";
        }
        return "?";
    }

private:
    ToolStandIn stand_in_;
    std::unique_ptr<SerialTool> tool_;
    std::vector<ToolEvent> events_;
    std::size_t checked_ = 0;
    std::vector<std::string> transcript_;
};

bool lit(const OutputLevels& l, uint8_t c) { return l.led == c; }

class Scenario : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        if (!GetParam().missing.empty()) GTEST_SKIP() << GetParam().missing;
        session_ = std::make_unique<Session>(GetParam());
        ASSERT_TRUE(s().until(ToolEvent::Kind::connected));
    }
    Session& s() { return *session_; }
    void to_running(uint8_t gripper = 1) {
        s().tool().link().send(type::start, {gripper});
        ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::running));
        ASSERT_TRUE(s().led(colour::white, "white"));
    }
    void to_active() {
        to_running();
        s().press(pins::grasp_button);
        ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper));
    }
    void to_saving() {
        to_active();
        s().press(pins::save_button);
        ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::saving));
        ASSERT_TRUE(s().until(ToolEvent::Kind::save_request));
    }
    void to_success() {
        to_saving();
        s().tool().link().send(type::save_result, {handler_protocol::result::success, handler_protocol::reason::none});
        ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::success));
    }

    std::unique_ptr<Session> session_;
};

TEST_P(Scenario, HandshakeReportsTheFirmwareAndTheWaitingState) {
    // 115200 baud within the 2 % a UART tolerates (16 MHz with U2X gives 117 647), 8 data bits.
    EXPECT_NEAR(s().stand_in().uart_baud(), 115200.0, 115200 * 0.025);
    EXPECT_EQ(s().stand_in().uart_data_bits(), 8u);
    EXPECT_EQ(s().tool().link().firmware().version(), "1.0.0");
    EXPECT_EQ(s().tool().link().firmware().protocol_version, handler_protocol::protocol_version);
    EXPECT_EQ(s().tool().link().firmware().capabilities, handler_tool::capabilities);
    s().tool().link().send(type::get_state, {});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::waiting_server));
    ASSERT_TRUE(s().led(colour::yellow, "yellow"));
    ASSERT_TRUE(s().led(colour::off, "the yellow blink's dark half"));
}

TEST_P(Scenario, StartGraspAndSaveWithSuccess) {
    ASSERT_NO_FATAL_FAILURE(to_running());
    EXPECT_FALSE(s().stand_in().levels().two_finger_relay);
    s().press(pins::grasp_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper));
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return lit(l, colour::cyan) && l.two_finger_relay; },
                            "cyan, gripper closed"));
    s().press(pins::save_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::save_request));
    ASSERT_TRUE(s().led(colour::blue, "the blue blink of Saving"));
    s().tool().link().send(type::save_result, {handler_protocol::result::success, handler_protocol::reason::none});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::success));
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return lit(l, colour::green) && l.two_finger_relay; },
                            "green, part still held"));
    s().press(pins::grasp_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::running));
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return lit(l, colour::white) && !l.two_finger_relay; },
                            "white, gripper open"));
}

TEST_P(Scenario, SaveWithAnErrorBlinksRedUntilGraspIsPressed) {
    ASSERT_NO_FATAL_FAILURE(to_saving());
    s().tool().link().send(type::save_result, {handler_protocol::result::error, handler_protocol::reason::tool_moving});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::error));
    ASSERT_TRUE(s().led(colour::red, "red"));
    ASSERT_TRUE(s().led(colour::off, "the red blink's dark half"));
    s().press(pins::save_button);  // not enabled in Error
    s().press(pins::grasp_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::running));
}

TEST_P(Scenario, HoldingSaveAfterASuccessRequestsACancel) {
    ASSERT_NO_FATAL_FAILURE(to_success());
    s().stand_in().hold(pins::save_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::cancelling));
    ASSERT_TRUE(s().until(ToolEvent::Kind::cancel_request));
    s().stand_in().release(pins::save_button);
    ASSERT_TRUE(s().led(colour::off, "the fast green blink's dark half"));
    s().tool().link().send(type::cancel_result, {handler_protocol::result::success, handler_protocol::reason::none});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper));
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return lit(l, colour::cyan) && l.two_finger_relay; },
                            "cyan: the part is still held and may be saved again"));
}

TEST_P(Scenario, ConfigureChangesTheHoldTime) {
    s().tool().link().send(type::configure, {0x2C, 0x01, 0, 0, 0, 0, 0, 0, 0, 0});  // hold 300 ms, the rest kept
    ASSERT_NO_FATAL_FAILURE(to_success());
    s().press(pins::save_button, 200);
    s().pump(milliseconds(500));
    s().tool().link().send(type::get_state, {});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::success)) << "200 ms is shorter than the hold";
    s().press(pins::save_button, 400);
    ASSERT_TRUE(s().until(ToolEvent::Kind::cancel_request));
}

TEST_P(Scenario, ResetReturnsToWaitingAndOpensTheGripper) {
    ASSERT_NO_FATAL_FAILURE(to_active());
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return l.two_finger_relay; }, "gripper closed"));
    s().tool().link().send(type::reset, {});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::waiting_server));
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return !l.two_finger_relay && lit(l, colour::yellow); },
                            "yellow, gripper open"));
}

TEST_P(Scenario, TheSuctionCupUsesItsOwnRelay) {
    ASSERT_NO_FATAL_FAILURE(to_running(3));
    s().press(pins::grasp_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper));
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return l.suction_relay && !l.two_finger_relay; },
                            "suction on, two-finger off"));
}

TEST_P(Scenario, AGlitchShorterThanTheDebounceIsIgnored) {
    ASSERT_NO_FATAL_FAILURE(to_running());
    s().press(pins::grasp_button, 5);
    s().pump(milliseconds(400));
    s().tool().link().send(type::get_state, {});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::running));
    EXPECT_EQ(s().stand_in().levels().led, colour::white);
}

TEST_P(Scenario, RefusalsNameTheReason) {
    s().tool().link().send(type::save_result, {handler_protocol::result::success, 0});
    ASSERT_TRUE(s().until(ToolEvent::Kind::refused));
    s().tool().link().send(type::start, {9});
    ASSERT_TRUE(s().until(ToolEvent::Kind::refused));
    s().tool().link().send(0x55, {});
    ASSERT_TRUE(s().until(ToolEvent::Kind::refused));
    const auto& t = s().transcript();
    ASSERT_GE(t.size(), 3u);
    EXPECT_EQ(t[t.size() - 3], "refused type 4: not now");
    EXPECT_EQ(t[t.size() - 2], "refused type 2: bad payload");
    EXPECT_EQ(t[t.size() - 1], "refused type 85: unknown type");
}

TEST_P(Scenario, TheOutputTestDrivesTheOutputs) {
    ASSERT_NO_FATAL_FAILURE(to_running());
    s().tool().link().send(type::test_outputs, {colour::magenta, 3});
    ASSERT_TRUE(s().outputs(
        [](const OutputLevels& l) { return lit(l, colour::magenta) && l.two_finger_relay && l.suction_relay; },
        "magenta and both relays"));
    s().press(pins::grasp_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper));
    ASSERT_TRUE(s().outputs([](const OutputLevels& l) { return lit(l, colour::cyan) && !l.suction_relay; },
                            "the output test ends with Running"));
}

TEST_P(Scenario, ASilentHostIsShownAndTheSessionCarriesOnWhenItSpeaksAgain) {
    ASSERT_NO_FATAL_FAILURE(to_active());
    ASSERT_TRUE(s().led(colour::cyan, "cyan"));
    const std::size_t seen_before = s().stand_in().levels_seen().size();
    // The host stops (a hung daemon): nothing is read or written for 1.5 s.
    ASSERT_TRUE(
        s().stand_in().wait_for([](const OutputLevels& l) { return l.led == colour::magenta; }, milliseconds(3000)))
        << "the fast magenta blink of Host lost";
    ASSERT_TRUE(s().stand_in().wait_for_changes(6, milliseconds(3000))) << "it blinks";
    EXPECT_TRUE(s().stand_in().levels().two_finger_relay) << "a held part is not dropped";
    s().pump(milliseconds(50));
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper)) << "the tool says where it was";
    ASSERT_TRUE(s().led(colour::cyan, "cyan again"));
    // Cyan, the blink and cyan again, and no colour between them: a colour changes at once, not pin by pin (off to
    // magenta through red, cyan to magenta through white), so whoever watches the LED never reads a state's colour
    // the tool is not in.
    const auto seen = s().stand_in().levels_seen();
    for (std::size_t i = seen_before; i < seen.size(); ++i) {
        const uint8_t led = seen[i].led;
        EXPECT_TRUE(led == colour::cyan || led == colour::magenta || led == colour::off)
            << "colour " << int(led) << " at change " << i - seen_before;
    }
}

TEST_P(Scenario, NoiseOnTheLineCostsNothing) {
    const int raw = ::open(s().stand_in().pty().c_str(), O_WRONLY | O_NOCTTY);
    ASSERT_GE(raw, 0);
    std::mt19937 random(11);
    for (int burst = 0; burst < 5; ++burst) {
        std::vector<uint8_t> noise(64);
        for (auto& byte : noise) byte = static_cast<uint8_t>(random());
        ASSERT_EQ(::write(raw, noise.data(), noise.size()), static_cast<ssize_t>(noise.size()));
        s().pump(milliseconds(30));
    }
    // A damaged frame (a start with a flipped payload bit) is dropped, not acted on.
    handler_protocol::Message start;
    start.type = type::start;
    start.seq = 200;
    start.length = 1;
    start.payload[0] = 1;
    uint8_t frame[handler_protocol::max_frame];
    const uint16_t length = handler_protocol::encode(start, frame, sizeof frame);
    frame[4] ^= 0x02;
    ASSERT_EQ(::write(raw, frame, length), length);
    ::close(raw);
    s().pump(milliseconds(300));
    s().tool().link().send(type::get_state, {});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::waiting_server)) << "the damaged start did nothing";
    ASSERT_NO_FATAL_FAILURE(to_running());
}

TEST_P(Scenario, ThePortClosedAndReopenedFindsTheToolWhereItWas) {
    ASSERT_NO_FATAL_FAILURE(to_active());
    s().reopen(milliseconds(200));
    ASSERT_TRUE(s().until(ToolEvent::Kind::connected));
    s().tool().link().send(type::get_state, {});
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper));
    // Closed for longer than the heartbeat timeout: the tool shows the lost host, then carries on.
    s().reopen(milliseconds(1500));
    EXPECT_EQ(s().stand_in().levels().two_finger_relay, true);
    ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::active_gripper));
    ASSERT_TRUE(s().until(ToolEvent::Kind::connected));
    s().press(pins::save_button);
    ASSERT_TRUE(s().until(ToolEvent::Kind::save_request));
}

// A pty's number, like a USB adaptor's name, comes back when nobody holds it: the replug is the new offer, whatever
// its name.
TEST_P(Scenario, ACableReplugHandsOverTheNewPortEvenUnderTheOldName) {
    ASSERT_NO_FATAL_FAILURE(to_running());
    for (int replug = 0; replug < 3; ++replug) {
        const auto [old, replugged] = s().replug_while_closed();
        ASSERT_TRUE(s().until(ToolEvent::Kind::connected)) << old << " -> " << replugged;
        s().tool().link().send(type::get_state, {});
        ASSERT_TRUE(s().until(ToolEvent::Kind::state_report, st::running));
    }
}

INSTANTIATE_TEST_SUITE_P(HandlerTool, Scenario, ::testing::Values(firmware_in_simavr(), software_twin()),
                         [](const ::testing::TestParamInfo<Backend>& info) { return info.param.name; });

// The whole catalogue in one session, on both: the twin must say and show exactly what the firmware does.
std::vector<std::string> full_session(const Backend& backend) {
    Session s(backend);
    EXPECT_TRUE(s.until(ToolEvent::Kind::connected));
    auto& link = s.tool().link();
    auto& tool = s.stand_in();
    auto relays = [](const OutputLevels& l) {
        return std::to_string(l.two_finger_relay) + std::to_string(l.suction_relay);
    };
    link.send(type::get_state, {});
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::waiting_server));
    link.send(type::save_result, {0, 0});
    EXPECT_TRUE(s.until(ToolEvent::Kind::refused));
    link.send(type::start, {2});
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::running));
    EXPECT_TRUE(s.led(colour::white, "white"));
    link.send(type::test_outputs, {colour::green, 2});
    EXPECT_TRUE(
        s.outputs([](const OutputLevels& l) { return l.led == colour::green && l.suction_relay; }, "the output test"));
    s.press(pins::grasp_button);
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::active_gripper));
    EXPECT_TRUE(s.led(colour::cyan, "cyan"));
    s.transcript().push_back("relays " + relays(tool.levels()));
    s.press(pins::save_button);
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::saving));
    link.send(type::save_result, {handler_protocol::result::error, handler_protocol::reason::object_not_found});
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::error));
    s.press(pins::grasp_button);
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::running));
    s.press(pins::grasp_button);
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::active_gripper));
    s.press(pins::save_button);
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::saving));
    link.send(type::save_result, {handler_protocol::result::success, handler_protocol::reason::none});
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::success));
    EXPECT_TRUE(s.led(colour::green, "green"));
    tool.hold(pins::save_button);
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::cancelling));
    tool.release(pins::save_button);
    link.send(type::cancel_result, {handler_protocol::result::error, handler_protocol::reason::storage_failed});
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::success));
    link.send(type::reset, {});
    EXPECT_TRUE(s.until(ToolEvent::Kind::state_report, st::waiting_server));
    EXPECT_TRUE(s.outputs([](const OutputLevels& l) { return !l.two_finger_relay && !l.suction_relay; }, "relays off"));
    return s.transcript();
}

TEST(TwinAndFirmware, AnswerTheSameSessionIdentically) {
    const Backend elf = firmware_in_simavr();
    if (!elf.missing.empty()) GTEST_SKIP() << elf.missing;
    const std::vector<std::string> firmware = full_session(elf);
    const std::vector<std::string> twin = full_session(software_twin());
    EXPECT_GE(firmware.size(), 15u);
    EXPECT_EQ(firmware, twin);
}

}  // namespace
