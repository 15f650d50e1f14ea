// stereo_tracker_tcp against the real tracker-sim over real TCP: averaging and the marker-to-TCP transform, a tool
// that moves during the window, a server that goes quiet, drops and comes back, and one that is not there.
#include "plugin_harness.hpp"
#include "sim_control.hpp"

#include <grasp/config/json_schema.hpp>

#include <grasp/geometry/pose.hpp>
#include <grasp/util/child_process.hpp>

#include <gtest/gtest.h>

#include <boost/asio.hpp>

#include <array>
#include <atomic>
#include <functional>
#include <istream>
#include <memory>
#include <thread>

namespace {

using namespace grasp;
using namespace std::chrono_literals;
using nlohmann::json;
namespace asio = boost::asio;

class Tracker {
public:
    explicit Tracker(std::vector<std::string> extra = {}) : process_(command(std::move(extra))) {
        const auto port = process_.wait_for_line("LISTENING ", 10s);
        if (!port) throw std::runtime_error("tracker-sim did not start");
        port_ = static_cast<unsigned short>(std::stoi(*port));
    }
    unsigned short port() const { return port_; }
    // One of the simulator's own messages, applied when this returns (a sim_mute: sent).
    void control(const json& message) { tracker_sim::send_control(port_, message); }

private:
    static std::vector<std::string> command(std::vector<std::string> extra) {
        std::vector<std::string> argv{GRASP_TRACKER_SIM,
                                      "--port",
                                      "0",
                                      "--heartbeat",
                                      "0.1",
                                      "--pose",
                                      "0.4 0.1 0.3 0 0 0.7071067811865476 0.7071067811865476"};
        argv.insert(argv.end(), extra.begin(), extra.end());
        return argv;
    }
    ChildProcess process_;
    unsigned short port_ = 0;
};

struct Outcome {
    grasp_status status;
    grasp_pose_result result;
    std::string message;
};

const grasp_localisation_interface& api(const plugins::PluginInstance& i) {
    return i.interface<grasp_localisation_interface>(GRASP_LOCALISATION_INTERFACE_ID);
}

// Polls check_ready until it answers `wanted` or `timeout` (a bound for a hang, not a speed claim) passes; the
// reason given with the last answer in `reason`.
bool readiness_within(const plugins::PluginInstance& i, grasp_status wanted, std::chrono::milliseconds timeout,
                      std::string* reason = nullptr) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        std::array<char, 512> text{};
        grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
        const grasp_status status = api(i).check_ready(i.raw(), &message);
        if (reason) *reason = text.data();
        if (status == wanted) return true;
        if (std::chrono::steady_clock::now() >= deadline) return false;
        std::this_thread::sleep_for(20ms);
    }
}
bool ready_within(const plugins::PluginInstance& i, std::chrono::milliseconds timeout) {
    return readiness_within(i, GRASP_OK, timeout);
}

Outcome pose(const plugins::PluginInstance& i, double window_s, double timeout_s = 3.0) {
    std::array<char, 512> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_pose_request request{sizeof(grasp_pose_request), 0, timeout_s, window_s};
    Outcome o{};
    o.status = api(i).get_pose(i.raw(), &request, &o.result, &message);
    o.message = text.data();
    return o;
}

TEST(StereoTrackerTcp, AveragesTheWindowAndAppliesTheMarkerToTcpTransform) {
    Tracker tracker({"--noise-mm", "0.3", "--noise-deg", "0.05"});
    const auto instance = harness::make_instance(
        GRASP_PLUGIN_FILE, {{"port", tracker.port()}, {"marker_to_tcp", {{"position", {0, 0, 0.1}}}}});
    ASSERT_TRUE(ready_within(*instance, 3s));
    const Outcome o = pose(*instance, 0.5);
    ASSERT_EQ(o.status, GRASP_OK) << o.message;
    EXPECT_GE(o.result.sample_count, 25u) << "60 Hz over 0.5 s";
    const geometry::Pose tcp = geometry::from_abi(o.result.pose);
    // The marker is turned 90° about z, so the TCP 0.1 m along its z stays above it.
    EXPECT_NEAR(tcp.position.x(), 0.4, 3e-4);
    EXPECT_NEAR(tcp.position.y(), 0.1, 3e-4);
    EXPECT_NEAR(tcp.position.z(), 0.4, 3e-4);
    EXPECT_NEAR(
        tcp.orientation.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))), 0.0,
        1e-3);
    EXPECT_NEAR(o.result.quality, 0.97, 1e-9);
}

TEST(StereoTrackerTcp, AToolThatMovesDuringTheWindowIsRefused) {
    Tracker tracker;
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", tracker.port()}});
    ASSERT_TRUE(ready_within(*instance, 3s));
    tracker.control({{"type", "sim_set"}, {"marker", "tool"}, {"velocity", {0.02, 0, 0}}});  // 2 cm/s
    const Outcome moving = pose(*instance, 0.5);
    EXPECT_EQ(moving.status, GRASP_ERROR_MOVING) << moving.message;
    EXPECT_NE(moving.message.find("the tool moved"), std::string::npos) << moving.message;
    tracker.control({{"type", "sim_set"}, {"marker", "tool"}, {"velocity", {0, 0, 0}}});
    EXPECT_EQ(pose(*instance, 0.3).status, GRASP_OK) << "still again";
}

TEST(StereoTrackerTcp, AnInvisibleOrUnknownMarkerIsNotReady) {
    Tracker tracker;
    const auto unknown = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", tracker.port()}, {"marker", "elbow"}});
    ASSERT_TRUE(ready_within(*unknown, 3s));
    const Outcome o = pose(*unknown, 0.0);
    EXPECT_EQ(o.status, GRASP_ERROR_NOT_READY);
    EXPECT_NE(o.message.find("unknown_marker"), std::string::npos) << o.message;
    const auto tool = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", tracker.port()}});
    ASSERT_TRUE(ready_within(*tool, 3s));
    tracker.control({{"type", "sim_set"}, {"marker", "tool"}, {"visible", false}});
    const Outcome hidden = pose(*tool, 0.2);
    EXPECT_EQ(hidden.status, GRASP_ERROR_NOT_READY) << hidden.message;
    EXPECT_NE(hidden.message.find("not_visible"), std::string::npos) << hidden.message;
}

// Each outage lasts far longer than the plugin needs to notice it, and the test waits for what it observes, not for
// a time: a loaded machine slows it down without failing it.
TEST(StereoTrackerTcp, ASilentServerIsLostAndFoundAgain) {
    Tracker tracker;
    const auto instance =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"port", tracker.port()}, {"heartbeat_timeout_s", 0.4}});
    ASSERT_TRUE(ready_within(*instance, 10s));
    tracker.control({{"type", "sim_mute"}, {"seconds", 4.0}});
    std::string reason;
    ASSERT_TRUE(readiness_within(*instance, GRASP_ERROR_NOT_READY, 3500ms, &reason)) << "never lost";
    EXPECT_NE(reason.find("no h"), std::string::npos) << "no heartbeat, or no hello: " << reason;
    EXPECT_TRUE(ready_within(*instance, 15s)) << "reconnected once the server speaks again";
    EXPECT_EQ(pose(*instance, 0.1).status, GRASP_OK);
}

TEST(StereoTrackerTcp, AServerThatRestartsIsReconnectedWithBackoff) {
    Tracker tracker;
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", tracker.port()}});
    ASSERT_TRUE(ready_within(*instance, 10s));
    tracker.control({{"type", "sim_drop"}, {"seconds", 4.0}});  // returns once the connection is closed
    ASSERT_TRUE(readiness_within(*instance, GRASP_ERROR_NOT_READY, 3500ms));
    const Outcome during = pose(*instance, 0.1, 0.5);
    EXPECT_EQ(during.status, GRASP_ERROR_NOT_READY) << during.message;
    EXPECT_NE(during.message.find("not connected"), std::string::npos) << during.message;
    EXPECT_TRUE(ready_within(*instance, 15s));
    EXPECT_EQ(pose(*instance, 0.1).status, GRASP_OK);
}

TEST(StereoTrackerTcp, NoServerIsNotReadyWithAReasonAndPoseRequestsFailAtOnce) {
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", 1}});
    std::string reason;
    ASSERT_TRUE(readiness_within(*instance, GRASP_ERROR_NOT_READY, 10s, &reason));
    EXPECT_NE(reason.find("not connected to the tracker at 127.0.0.1:1"), std::string::npos) << reason;
    // Not connected is known at once: the request fails rather than waiting out its 30 s timeout (the 10 s bound
    // tells the two apart on any machine).
    const auto start = std::chrono::steady_clock::now();
    const Outcome o = pose(*instance, 0.5, 30.0);
    EXPECT_EQ(o.status, GRASP_ERROR_NOT_READY) << o.message;
    EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
}

// A tracking server that misbehaves on purpose, written here from the protocol page rather than from the codec: it
// sends `greeting` to each client that connects, then answers each line it reads with `answer(line)`.
class ScriptedServer {
public:
    using Answer = std::function<std::vector<std::string>(const json& line)>;
    explicit ScriptedServer(std::vector<std::string> greeting, Answer answer = {}) :
        greeting_(std::move(greeting)), answer_(std::move(answer)) {
        accept();
        thread_ = std::thread([this] { io_.run(); });
    }
    ~ScriptedServer() {
        io_.stop();
        thread_.join();
    }
    unsigned short port() const { return acceptor_.local_endpoint().port(); }
    int connections() const { return connections_; }

private:
    struct Session {
        explicit Session(asio::io_context& io) : socket(io) {}
        asio::ip::tcp::socket socket;
        asio::streambuf input;
    };
    void accept() {
        auto session = std::make_shared<Session>(io_);
        acceptor_.async_accept(session->socket, [this, session](boost::system::error_code error) {
            if (error) return;
            ++connections_;
            send(*session, greeting_);
            read(session);
            accept();
        });
    }
    void read(const std::shared_ptr<Session>& session) {
        asio::async_read_until(session->socket, session->input, '\n',
                               [this, session](boost::system::error_code error, std::size_t) {
                                   if (error) return;
                                   std::istream stream(&session->input);
                                   std::string line;
                                   std::getline(stream, line);
                                   const json m = json::parse(line, nullptr, false);
                                   if (answer_ && m.is_object() && m.value("type", "") != "heartbeat") {
                                       send(*session, answer_(m));
                                   }
                                   read(session);
                               });
    }
    static void send(Session& session, const std::vector<std::string>& lines) {
        boost::system::error_code ignored;
        for (const std::string& line : lines) asio::write(session.socket, asio::buffer(line), ignored);
    }

    std::vector<std::string> greeting_;
    Answer answer_;
    asio::io_context io_;
    asio::ip::tcp::acceptor acceptor_{io_, {asio::ip::address_v4::loopback(), 0}};
    std::atomic<int> connections_{0};
    std::thread thread_;
};

const std::string hello_line =
    R"({"type":"hello","protocol":1,"server":"scripted","heartbeat_s":0.2,"rate_hz":60.0,"markers":["tool"]})"
    "\n";

// Waits until check_ready's reason holds `words` (it says "connecting" or the like before the first answer).
std::string reason_within(const plugins::PluginInstance& i, const std::string& words, std::chrono::seconds timeout) {
    std::string reason;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (readiness_within(i, GRASP_ERROR_NOT_READY, 0ms, &reason) && reason.find(words) != std::string::npos) break;
        std::this_thread::sleep_for(20ms);
    }
    return reason;
}

TEST(StereoTrackerTcp, AServerSpeakingAnotherVersionIsNotReadyAndSaysWhich) {
    ScriptedServer server({R"({"type":"hello","protocol":2,"heartbeat_s":0.2})"
                           "\n"});
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", server.port()}});
    const std::string reason = reason_within(*instance, "protocol 2", 10s);
    EXPECT_NE(reason.find("protocol error: the server speaks protocol 2, this client 1"), std::string::npos) << reason;
}

TEST(StereoTrackerTcp, GarbageOrAnOverlongLineDropsTheLinkWithTheReason) {
    ScriptedServer garbage({"HTTP/1.1 200 OK\r\n"});  // something else listens on the port
    const auto first = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", garbage.port()}});
    std::string reason = reason_within(*first, "not a JSON object", 10s);
    EXPECT_NE(reason.find("protocol error: not a JSON object: HTTP/1.1"), std::string::npos) << reason;
    // Over the page's 1 MiB per line, without a newline: refused, not buffered without end.
    ScriptedServer flood({hello_line, std::string(2 << 20, 'x')});
    const auto second = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", flood.port()}});
    reason = reason_within(*second, "longer than", 10s);
    EXPECT_NE(reason.find("protocol error: a line longer than 1048576 bytes"), std::string::npos) << reason;
}

TEST(StereoTrackerTcp, NoHelloWithinTheTimeoutIsALostLink) {
    ScriptedServer mute({});
    const auto instance =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"port", mute.port()}, {"heartbeat_timeout_s", 0.3}});
    const std::string reason = reason_within(*instance, "no hello", 10s);
    EXPECT_NE(reason.find("no hello from the server within 0.30 s"), std::string::npos) << reason;
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (mute.connections() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
    EXPECT_GE(mute.connections(), 2) << "it tries again";
}

TEST(StereoTrackerTcp, ABadSampleFailsTheRequestAndAnAnswerToAnotherIsIgnored) {
    // A zero quaternion is no rotation: the reply is a protocol error, and the request fails with it.
    ScriptedServer zero({hello_line}, [](const json& request) -> std::vector<std::string> {
        return {json{{"type", "pose_reply"},
                     {"id", request["id"]},
                     {"marker", "tool"},
                     {"samples",
                      {{{"time_s", 1.0}, {"position", {0, 0, 0}}, {"orientation", {0, 0, 0, 0}}, {"quality", 1.0}}}}}
                    .dump() +
                "\n"};
    });
    const auto instance =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"port", zero.port()}, {"heartbeat_timeout_s", 30}});
    ASSERT_TRUE(ready_within(*instance, 10s));
    const Outcome bad = pose(*instance, 0.0, 10.0);
    EXPECT_EQ(bad.status, GRASP_ERROR_NOT_READY) << bad.message;
    EXPECT_NE(bad.message.find("'orientation' is a zero quaternion"), std::string::npos) << bad.message;
    // Replies that answer no request of ours are not taken for an answer: the request times out.
    ScriptedServer astray({hello_line}, [](const json& request) -> std::vector<std::string> {
        return {json{{"type", "error"}, {"id", request["id"].get<uint64_t>() + 1000}, {"code", "x"}, {"message", "y"}}
                    .dump() +
                "\n"};
    });
    const auto other =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"port", astray.port()}, {"heartbeat_timeout_s", 30}});
    ASSERT_TRUE(ready_within(*other, 10s));
    const Outcome unanswered = pose(*other, 0.0, 0.5);
    EXPECT_EQ(unanswered.status, GRASP_ERROR_TIMEOUT) << unanswered.message;
    EXPECT_NE(unanswered.message.find("no answer from the tracker"), std::string::npos) << unanswered.message;
}

TEST(StereoTrackerTcp, RefusesBadConfigurations) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"port", 0}}), std::exception);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"reconnect_min_s", 3}, {"reconnect_max_s", 1}}),
                 std::exception);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"marker_to_tcp", {{"orientation", {0, 0, 0, 0}}}}}),
                 std::exception);
    // A link never lost, a reconnection never tried: a minute is the longest any of them may be.
    const auto library = plugins::PluginLibrary::open(GRASP_PLUGIN_FILE);
    const nlohmann::json schema = nlohmann::json::parse(library->descriptors().at(0)->config_schema);
    for (const char* key : {"heartbeat_timeout_s", "reconnect_min_s", "reconnect_max_s"}) {
        const auto violations = config::validate({{key, 1e308}}, schema);
        ASSERT_EQ(violations.size(), 1u) << key;
        EXPECT_EQ(violations[0].pointer, std::string("/") + key);
        EXPECT_TRUE(config::validate({{key, 60}}, schema).empty()) << key;
    }
}

}  // namespace
