// stereo_tracker_tcp against the real tracker-sim over real TCP: averaging and the marker-to-TCP transform, a tool
// that moves during the window, a server that goes quiet, drops and comes back, and one that is not there.
#include "plugin_harness.hpp"

#include <grasp/geometry/pose.hpp>
#include <grasp/util/child_process.hpp>

#include <boost/asio.hpp>
#include <gtest/gtest.h>

#include <array>
#include <thread>

namespace {

using namespace grasp;
using namespace std::chrono_literals;
using nlohmann::json;

class Tracker {
public:
    explicit Tracker(std::vector<std::string> extra = {}) : process_(command(std::move(extra))) {
        const auto port = process_.wait_for_line("LISTENING ", 10s);
        if (!port) throw std::runtime_error("tracker-sim did not start");
        port_ = static_cast<unsigned short>(std::stoi(*port));
    }
    unsigned short port() const { return port_; }
    // Sends one of the simulator's own messages on a connection of its own.
    void control(const json& message) {
        boost::asio::io_context io;
        boost::asio::ip::tcp::socket socket(io);
        socket.connect({boost::asio::ip::make_address("127.0.0.1"), port_});
        boost::asio::write(socket, boost::asio::buffer(message.dump() + "\n"));
        std::this_thread::sleep_for(50ms);  // let it act before the connection closes
    }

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

bool ready_within(const plugins::PluginInstance& i, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (api(i).check_ready(i.raw(), nullptr) == GRASP_OK) return true;
        std::this_thread::sleep_for(20ms);
    }
    return false;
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

TEST(StereoTrackerTcp, ASilentServerIsLostAndFoundAgain) {
    Tracker tracker;
    const auto instance =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"port", tracker.port()}, {"heartbeat_timeout_s", 0.4}});
    ASSERT_TRUE(ready_within(*instance, 3s));
    tracker.control({{"type", "sim_mute"}, {"seconds", 1.5}});
    std::this_thread::sleep_for(700ms);
    std::array<char, 512> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    EXPECT_EQ(api(*instance).check_ready(instance->raw(), &message), GRASP_ERROR_NOT_READY);
    EXPECT_NE(std::string(text.data()).find("no h"), std::string::npos) << "no heartbeat, or no hello: " << text.data();
    EXPECT_TRUE(ready_within(*instance, 5s)) << "reconnected once the server speaks again";
    EXPECT_EQ(pose(*instance, 0.1).status, GRASP_OK);
}

TEST(StereoTrackerTcp, AServerThatRestartsIsReconnectedWithBackoff) {
    Tracker tracker;
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", tracker.port()}});
    ASSERT_TRUE(ready_within(*instance, 3s));
    tracker.control({{"type", "sim_drop"}, {"seconds", 1.0}});
    std::this_thread::sleep_for(300ms);
    const Outcome during = pose(*instance, 0.1, 0.5);
    EXPECT_EQ(during.status, GRASP_ERROR_NOT_READY) << during.message;
    EXPECT_NE(during.message.find("not connected"), std::string::npos) << during.message;
    EXPECT_TRUE(ready_within(*instance, 5s));
    EXPECT_EQ(pose(*instance, 0.1).status, GRASP_OK);
}

TEST(StereoTrackerTcp, NoServerIsNotReadyWithAReasonAndTheTimeoutHolds) {
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, {{"port", 1}});
    std::this_thread::sleep_for(100ms);
    std::array<char, 512> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    EXPECT_EQ(api(*instance).check_ready(instance->raw(), &message), GRASP_ERROR_NOT_READY);
    EXPECT_NE(std::string(text.data()).find("127.0.0.1:1"), std::string::npos) << text.data();
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(pose(*instance, 0.5, 1.0).status, GRASP_ERROR_NOT_READY);
    EXPECT_LT(std::chrono::steady_clock::now() - start, 1500ms);
}

TEST(StereoTrackerTcp, RefusesBadConfigurations) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"port", 0}}), std::exception);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"reconnect_min_s", 3}, {"reconnect_max_s", 1}}),
                 std::exception);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"marker_to_tcp", {{"orientation", {0, 0, 0, 0}}}}}),
                 std::exception);
}

}  // namespace
