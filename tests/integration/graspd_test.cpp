// graspd end to end: the real daemon with the handler tool's twin on a pty, tracker-sim as the tool localiser's
// executor over real TCP, static_pose for the object, and its HTTP API. Teaching, refusals, cancels, export and
// selection; kill -9 and resume; the tracker dropping and the serial cable pulled; executors, terminators, bad input.
#include "plugin_harness.hpp"
#include "teaching_cell.hpp"

#include <grasp/web/http_client.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/util/child_process.hpp>
#include <grasp/util/process.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <random>
#include <thread>

#include <sys/socket.h>

namespace {

using namespace grasp;
using namespace std::chrono_literals;
using nlohmann::json;
namespace asio = boost::asio;
namespace pins = handler_tool::pins;

using web::HttpReply;

HttpReply call(unsigned short port, const std::string& method, const std::string& target,
               const std::string& body = "") {
    return web::http_call(port, method, target, body);
}
HttpReply get(unsigned short port, const std::string& target) { return call(port, "GET", target); }
HttpReply post(unsigned short port, const std::string& target, const json& body = json::object()) {
    return call(port, "POST", target, body.dump());
}

// A subscriber of graspd's WebSocket event stream. Reads give up after `timeout` (SO_RCVTIMEO), so a test that
// waits for an event that never comes fails instead of hanging.
class EventClient {
public:
    EventClient(unsigned short port, const std::string& token = "") : socket_(io_) {
        boost::beast::get_lowest_layer(socket_).connect({asio::ip::make_address("127.0.0.1"), port});
        const timeval timeout{5, 0};
        setsockopt(boost::beast::get_lowest_layer(socket_).native_handle(), SOL_SOCKET, SO_RCVTIMEO, &timeout,
                   sizeof timeout);
        if (!token.empty()) {
            socket_.set_option(boost::beast::websocket::stream_base::decorator(
                [token](boost::beast::websocket::request_type& r) { r.set("Authorization", "Bearer " + token); }));
        }
        socket_.handshake("127.0.0.1", "/events/stream");
    }
    // The next event, or null when none came in time.
    json next() {
        boost::beast::flat_buffer buffer;
        boost::beast::error_code error;
        socket_.read(buffer, error);
        if (error) return nullptr;
        return json::parse(boost::beast::buffers_to_string(buffer.data()));
    }
    // Reads until an event of `kind` (and returns it) or until the stream goes quiet (null).
    json until(const std::string& kind) {
        for (json e = next(); !e.is_null(); e = next()) {
            seen_.push_back(e);
            if (e["event"] == kind) return e;
        }
        return nullptr;
    }
    const std::vector<json>& seen() const { return seen_; }

private:
    asio::io_context io_;
    boost::beast::websocket::stream<asio::ip::tcp::socket> socket_;
    std::vector<json> seen_;
};

// graspd in a teaching cell (hosts/teaching_cell): the tool's twin behind a symlink (so the "cable" can be
// replugged), the tracker simulator started by graspd itself, the object in a fixture.
class Cell : public ::testing::Test {
protected:
    void SetUp() override {
        tracker_port_ = cell_.tracker_port();
        plug_tool();
        write("tracker.yaml", "port: " + std::to_string(tracker_port_) + "\nheartbeat_timeout_s: 0.5\n");
        write("object.yaml", "position: [0.5, 0.0, 0.02]\norientation: [0, 0, 0, 1]\n");
        write("cascade.yaml", "1_euclidean:\n  weight: 1.0\n");
        config_ = "tool:\n  device: " + cell_.tool_device().string() +
                  "\n  gripper_type: 1\n  gripper_parameters: [125, 0.085, 0.14, 0.11, 0.14, 3]\n  hold_ms: 600\n"
                  "localisation:\n  tool:\n    plugin_name: stereo_tracker_tcp\n    plugin_config_file: tracker.yaml\n"
                  "    executor_cmd: " +
                  cell_.tracker_command("--heartbeat 0.1 --noise-mm 0.05 --pose '0.5 0.1 0.3 0 0 0 1'") +
                  "\n    terminator_cmd: touch " + (dir() / "terminated").string() +
                  "\n    acquisition_window_s: 0.5\n    ready_timeout_s: 10\n"
                  "  object:\n    plugin_name: static_pose\n    plugin_config_file: object.yaml\n"
                  "teaching:\n  output_dir: session\n"
                  "selection:\n  cascades:\n    default: cascade.yaml\n"
                  "api:\n  port: 0\n";
        write("graspd.yaml", config_);
    }

    static cell::Programs built_programs() {
        return {harness::program("graspd"), harness::program("tracker-sim"), harness::program("handler-tool-twin"),
                harness::program("handler-tool-sim"), harness::build_dir() / "firmware" / "handler_tool.elf"};
    }

    const std::filesystem::path& dir() const { return folder_.path(); }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir() / name) << text; }

    // The twin unless a test runs on the firmware in simavr (ToolCell); the firmware must then be there, not the twin
    // in its place.
    virtual bool firmware() const { return false; }
    void plug_tool() {
        const std::string plugged = cell_.plug_tool(firmware());
        if (firmware() && plugged.find("the real firmware") == std::string::npos) {
            throw std::runtime_error("the firmware in simavr was asked for, and plugged: " + plugged);
        }
    }
    void unplug_tool() { cell_.unplug_tool(); }

    void start_daemon() {
        cell_.start_graspd(dir() / "graspd.yaml");
        port_ = cell_.api_port();
    }
    ChildProcess& daemon() { return cell_.graspd(); }
    grasp::cell::ToolStandIn& tool() { return cell_.tool(); }
    json status() { return cell_.status(); }
    void wait_teaching() { ASSERT_TRUE(cell_.wait_teaching(15s)) << status().dump(2); }
    std::size_t grasps() { return status()["grasps"].get<std::size_t>(); }

    void press(pins::Pin button, uint32_t ms = 60) { cell_.press(button, ms); }
    bool led(uint8_t colour, std::chrono::milliseconds timeout = 5s) { return cell_.led_shows(colour, timeout); }
    void tracker(const json& message) { cell_.tell_tracker(message); }
    // Grasp, save, and wait for the answer: green (stored) or red (refused).
    void teach_one() {
        press(pins::grasp_button);
        ASSERT_TRUE(led(handler_tool::colour::cyan))
            << "LED " << int(tool().levels().led) << ", " << tool().changes().size()
            << " output changes; graspd: " << status().dump();
        press(pins::save_button);
        ASSERT_TRUE(led(handler_tool::colour::green)) << status().dump(2);
        press(pins::grasp_button);  // back to Running
        ASSERT_TRUE(led(handler_tool::colour::white));
    }

    harness::TemporaryFolder folder_;
    cell::TeachingCell cell_{folder_.path(), built_programs()};
    unsigned short tracker_port_ = 0, port_ = 0;
    std::string config_;
};

// The cell tests whose outcome is the tool's: each runs on the tool's software twin and on the real firmware in
// simavr, which must behave the same.
class ToolCell : public Cell, public ::testing::WithParamInterface<bool> {
protected:
    bool firmware() const override { return GetParam(); }
};

INSTANTIATE_TEST_SUITE_P(Tool, ToolCell, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "FirmwareInSimavr" : "Twin"; });

TEST_P(ToolCell, TeachRefuseCancelExportAndSelect) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    EXPECT_EQ(status()["tool"]["firmware"], "1.0.0");
    ASSERT_NO_FATAL_FAILURE(teach_one());
    EXPECT_EQ(grasps(), 1u);

    // The dataset on disk already holds it: the tool at (0.5, 0.1, 0.3), the object at (0.5, 0, 0.02).
    const auto file = dir() / "session" / "dataset.yaml";
    const dataset::Dataset exported = dataset::load_dataset(file);
    ASSERT_EQ(exported.candidates.size(), 1u);
    EXPECT_EQ(exported.candidates[0].method_type, 2);
    EXPECT_EQ(exported.candidates[0].gripper_parameters.size(), 6u);
    EXPECT_TRUE(exported.candidates[0].pose.position.isApprox(Eigen::Vector3d(0.0, 0.1, 0.28), 1e-3))
        << exported.candidates[0].pose.position.transpose();

    // The operator moves while saving: refused, and the tool blinks red.
    press(pins::grasp_button);
    ASSERT_TRUE(led(handler_tool::colour::cyan));
    tracker({{"type", "sim_set"}, {"marker", "tool"}, {"velocity", {0.05, 0, 0}}});
    press(pins::save_button);
    ASSERT_TRUE(led(handler_tool::colour::red)) << status().dump(2);
    tracker({{"type", "sim_set"},
             {"marker", "tool"},
             {"velocity", {0, 0, 0}},
             {"position", {0.5, 0.1, 0.3}},
             {"orientation", {0, 0, 0, 1}}});
    EXPECT_EQ(grasps(), 1u);
    const json events = get(port_, "/events").body["events"];
    bool moving = false;
    for (const json& e : events)
        moving = moving || (e["event"] == "save_refused" && e.value("reason", "") == "tool moving");
    EXPECT_TRUE(moving) << events.dump(2);

    // Save again, then hold save: the cancel removes it.
    press(pins::grasp_button);
    ASSERT_TRUE(led(handler_tool::colour::white));
    press(pins::grasp_button);
    ASSERT_TRUE(led(handler_tool::colour::cyan));
    press(pins::save_button);
    ASSERT_TRUE(led(handler_tool::colour::green));
    EXPECT_EQ(grasps(), 2u);
    press(pins::save_button, 900);  // longer than hold_ms (600)
    ASSERT_TRUE(led(handler_tool::colour::cyan)) << "cancelled: the part is still held";
    EXPECT_EQ(grasps(), 1u);

    // Selection over HTTP, on the exported file.
    const json request = {{"cascade", "default"},
                          {"dataset_file", file.string()},
                          {"object_pose", {0.5, 0, 0.02, 0, 0, 0, 1}},
                          {"tcp_pose", {0.5, 0.1, 0.4, 0, 0, 0, 1}}};
    const HttpReply selected = post(port_, "/select", request);
    ASSERT_EQ(selected.status, 200u) << selected.body.dump(2);
    EXPECT_TRUE(selected.body["feasible"].get<bool>());
    EXPECT_EQ(selected.body["best"]["id"], "candidate_1") << "grasp 1, by its sequence: " << selected.body.dump(2);

    // The GUI's Undo takes only what the GUI placed: the operator's taught grasp stays.
    const HttpReply refused = post(port_, "/grasps/delete-last");
    EXPECT_EQ(refused.status, 409u);
    EXPECT_NE(refused.body.dump().find("taught with the handler tool"), std::string::npos) << refused.body.dump();
    EXPECT_EQ(grasps(), 1u);
    const json far = {{"pose", {{"position", {1e308, 0, 0.1}}, {"orientation", {1, 0, 0, 0}}}}};
    EXPECT_EQ(post(port_, "/grasps/manual", far).status, 400u) << "a grasp 1e308 m away";
    const json many = {{"pose", {{"position", {0, 0, 0.1}}, {"orientation", {1, 0, 0, 0}}}},
                       {"dofs", std::vector<double>(1000, 0.1)}};
    EXPECT_EQ(post(port_, "/grasps/manual", many).status, 400u) << "more DOFs than the gripper has";
    const json manual = {{"pose", {{"position", {0, 0, 0.1}}, {"orientation", {1, 0, 0, 0}}}}};
    EXPECT_EQ(post(port_, "/grasps/manual", manual).status, 200u);
    EXPECT_EQ(grasps(), 2u);
    EXPECT_EQ(post(port_, "/grasps/delete-last").status, 200u);
    EXPECT_EQ(grasps(), 1u);
}

TEST_F(Cell, TheEventStreamSendsTheBacklogThenEachEventAsItHappens) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    EventClient events(port_);
    EXPECT_FALSE(events.until("tool_connected").is_null()) << "the backlog has the tool's handshake";
    ASSERT_NO_FATAL_FAILURE(teach_one());
    const json taught = events.until("grasp_taught");
    ASSERT_FALSE(taught.is_null()) << json(events.seen()).dump(2);
    EXPECT_EQ(taught["sequence"], 1);
    EXPECT_TRUE(taught["candidate"].is_object() && taught["tool_in_world"].is_object()) << taught.dump(2);
    bool log_line = false, tool_state = false;
    uint64_t last_seq = 0;
    for (const json& e : events.seen()) {
        log_line = log_line || (e["event"] == "log" && e["level"] == "info");
        tool_state = tool_state || e["event"] == "tool_state";
        EXPECT_GT(e["seq"].get<uint64_t>(), last_seq) << "events arrive in order, each once";
        last_seq = e["seq"].get<uint64_t>();
    }
    EXPECT_TRUE(log_line && tool_state) << json(events.seen()).dump(2);
    EXPECT_EQ(call(port_, "GET", "/events/nothing").status, 404u);
}

TEST_F(Cell, BadRequestsGetFourHundredsNamingTheField) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    EXPECT_EQ(call(port_, "POST", "/select", "{not json").status, 400u);
    EXPECT_EQ(call(port_, "POST", "/select", "[1, 2]").status, 400u);
    EXPECT_EQ(get(port_, "/nowhere").status, 404u);
    EXPECT_EQ(get(port_, "/select").status, 405u);
    // Timings the protocol's limits refuse, before a tool is even asked (docs/protocol/handler-tool.md §6).
    const HttpReply eager = post(port_, "/tool/configure", {{"heartbeat_timeout_ms", 100}});
    EXPECT_EQ(eager.status, 400u);
    EXPECT_EQ(eager.body["field"], "heartbeat_timeout_ms") << eager.body.dump();
    const HttpReply dead = post(port_, "/tool/configure", {{"debounce_ms", 60000}});
    EXPECT_EQ(dead.status, 400u);
    EXPECT_EQ(dead.body["field"], "debounce_ms") << dead.body.dump();
    // A misspelt member is refused on every body that names its members, never ignored.
    for (const char* endpoint : {"/tool/configure", "/tool/test", "/grasps/manual"}) {
        const HttpReply misspelt = post(port_, endpoint, {{"hold_m", 900}, {"led", 1}, {"relays", 0}});
        EXPECT_EQ(misspelt.status, 400u) << endpoint;
        EXPECT_EQ(misspelt.body["field"], "hold_m") << endpoint << " " << misspelt.body.dump();
        EXPECT_NE(misspelt.body.dump().find("unknown member (known: "), std::string::npos) << misspelt.body.dump();
    }
    const HttpReply missing = post(port_, "/select", {{"cascade", "default"}, {"dataset_file", "x.yaml"}});
    EXPECT_EQ(missing.status, 400u);
    EXPECT_EQ(missing.body["field"], "object_pose") << missing.body.dump();
    const HttpReply pose = post(port_, "/select", {{"dataset_file", "x.yaml"}, {"object_pose", {1, 2, 3}}});
    EXPECT_EQ(pose.body["field"], "object_pose");
    const HttpReply cascade = post(port_, "/select", {{"cascade", "nope"}, {"dataset_file", "x.yaml"}});
    EXPECT_EQ(cascade.body["field"], "cascade");
    const HttpReply file = post(
        port_, "/select", {{"dataset_file", (dir() / "absent.yaml").string()}, {"object_pose", {0, 0, 0, 0, 0, 0, 1}}});
    EXPECT_EQ(file.status, 400u) << file.body.dump();
    EXPECT_NE(file.body["error"].get<std::string>().find("absent.yaml"), std::string::npos) << file.body.dump();
    EXPECT_EQ(post(port_, "/datasets", {{"name", "x"}}).body["field"], "file");
    // Files outside the data folders (here the configuration's folder) are refused alike, existing or not.
    const json identity = {0, 0, 0, 0, 0, 0, 1};
    const HttpReply shadow = post(port_, "/select", {{"dataset_file", "/etc/passwd"}, {"object_pose", identity}});
    const HttpReply nothing =
        post(port_, "/select", {{"dataset_file", "/etc/no-such-file"}, {"object_pose", identity}});
    EXPECT_EQ(shadow.status, 400u);
    EXPECT_EQ(shadow.body["field"], "dataset_file");
    EXPECT_NE(shadow.body["error"].get<std::string>().find("outside graspd's data folders"), std::string::npos)
        << shadow.body.dump();
    const auto after_name = [](const HttpReply& reply) {
        const std::string error = reply.body["error"];
        return error.substr(error.find("' is"));
    };
    EXPECT_EQ(after_name(nothing), after_name(shadow)) << "no existence oracle: " << nothing.body.dump();
    const HttpReply climb = post(port_, "/datasets", {{"name", "x"}, {"file", "../../etc/passwd"}});
    EXPECT_EQ(climb.status, 400u);
    EXPECT_EQ(climb.body["field"], "file");
    EXPECT_EQ(get(port_, "/status").status, 200u) << "still serving";
}

TEST_P(ToolCell, KillNineKeepsEveryAcknowledgedGraspAndTakesItsChildrenAlong) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    ASSERT_NO_FATAL_FAILURE(teach_one());
    ASSERT_NO_FATAL_FAILURE(teach_one());
    ::kill(daemon().pid(), SIGKILL);
    daemon().stop();
    EXPECT_TRUE(cell::eventually([&] { return !cell::port_open(tracker_port_); }, 5s))
        << "the tracker executor outlived graspd";
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    EXPECT_EQ(grasps(), 2u) << "both acknowledged grasps are back";
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    ASSERT_NO_FATAL_FAILURE(teach_one());
    EXPECT_EQ(grasps(), 3u);
}

// Selections on a large dataset_file queue on the selection workers; a save has a thread of its own, so its answer
// does not wait for them, and the queue is bounded: beyond selection/max_pending_requests a request gets 503.
TEST_P(ToolCell, SavesAreAnsweredWhileSelectionsQueueAndTheQueueIsBounded) {
    dataset::Dataset large;
    for (std::size_t i = 0; i < 100000; ++i) {
        dataset::Candidate c;
        c.id = dataset::candidate_id(i);
        c.method_type = 3;
        c.gripper_type = 1;
        c.gripper_parameters = {125, 0.085, 0.14, 0.11, 0.14, 3};
        c.pose.position = {0.001 * static_cast<double>(i % 100), 0.0, 0.05};
        large.candidates.push_back(std::move(c));
    }
    dataset::write_dataset(dir() / "large.yaml", large);
    std::string bounded = config_;
    bounded.replace(bounded.find("selection:\n"), 11, "selection:\n  max_pending_requests: 4\n");
    write("graspd.yaml", bounded);
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    press(pins::grasp_button);
    ASSERT_TRUE(led(handler_tool::colour::cyan));

    const json request = {{"dataset_file", "large.yaml"}, {"object_pose", {0.5, 0, 0.02, 0, 0, 0, 1}}};
    std::vector<std::thread> clients;
    std::vector<HttpReply> replies(10);
    for (std::size_t i = 0; i < replies.size(); ++i) {
        clients.emplace_back([&, i] { replies[i] = post(port_, "/select", request); });
    }
    press(pins::save_button);
    const bool stored = led(handler_tool::colour::green, 60s);
    for (auto& client : clients) client.join();
    ASSERT_TRUE(stored) << status().dump(2);

    std::size_t answered = 0, busy = 0;
    double fastest_selection_ms = 1e300;
    for (const HttpReply& reply : replies) {
        if (reply.status == 200u) {
            ++answered;
            fastest_selection_ms = std::min(fastest_selection_ms, reply.body["server_ms"].get<double>());
        } else if (reply.status == 503u) {
            ++busy;
            EXPECT_NE(reply.body["error"].get<std::string>().find("max_pending_requests"), std::string::npos);
        } else {
            ADD_FAILURE() << reply.status << " " << reply.body.dump();
        }
    }
    EXPECT_GE(answered, 1u);
    EXPECT_GE(busy, 1u) << "ten requests at once, four allowed to wait";
    EXPECT_LE(answered, 10u - busy);
    const double save_ms = status()["save_to_ack_latency"]["last_ms"].get<double>();
    EXPECT_LT(save_ms, fastest_selection_ms)
        << "the save waited for the selection workers: " << save_ms << " ms, a selection " << fastest_selection_ms;
}

// Fault injection: at a random moment of a save (seeded, so a failure can be replayed), from before the
// acquisition window to after the answer, graspd is killed and started again, or the tool's cable is pulled and
// plugged back. Whatever the moment, the tool's answer, the journal and the exported dataset agree: green if and
// only if the grasp is stored, red if and only if not.
TEST_P(ToolCell, AKillOrACablePullAtAnyMomentOfASaveLeavesToolJournalAndDatasetAgreeing) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    std::mt19937 random(20261216);
    std::uniform_int_distribution<int> moment_ms(0, 1200);  // the window is 0.5 s; storing and answering follow
    const auto exported = dir() / "session" / "dataset.yaml";
    std::size_t stored = 0, refused = 0;
    for (int trial = 0; trial < 8; ++trial) {
        try {  // a throw (a stand-in or a request giving up) names its trial
            const int moment = moment_ms(random);
            const bool kill = trial % 2 == 0;
            SCOPED_TRACE("trial " + std::to_string(trial) + ": " + (kill ? "graspd killed " : "the cable pulled ") +
                         std::to_string(moment) + " ms after the save press");
            const std::size_t before = grasps();
            press(pins::grasp_button);
            ASSERT_TRUE(led(handler_tool::colour::cyan)) << status().dump(2);
            press(pins::save_button);
            std::this_thread::sleep_for(std::chrono::milliseconds(moment));
            if (kill) {
                ::kill(daemon().pid(), SIGKILL);
                daemon().stop();
                ASSERT_NO_FATAL_FAILURE(start_daemon());
            } else {
                cell_.pull_cable();
            }
            // The tool waits (Saving, or Host lost over it) until graspd, new or reconnected, resolves its answer.
            bool green = false, red = false;
            ASSERT_TRUE(cell::eventually(
                [&] {
                    green = tool().levels().led == handler_tool::colour::green;
                    red = tool().levels().led == handler_tool::colour::red;
                    return green || red;
                },
                20s))
                << "the tool never heard an answer: " << status().dump(2);
            const std::size_t after = grasps();
            EXPECT_EQ(after, before + (green ? 1 : 0)) << (green ? "told stored" : "told refused") << status().dump(2);
            EXPECT_EQ(dataset::load_dataset(exported).candidates.size(), after) << "the export follows the journal";
            (green ? stored : refused) += 1;
            press(pins::grasp_button);  // Success or Error → Running
            ASSERT_TRUE(led(handler_tool::colour::white)) << status().dump(2);
            ASSERT_NO_FATAL_FAILURE(wait_teaching());
        } catch (const std::exception& e) {
            FAIL() << "trial " << trial << " threw: " << e.what();
        }
    }
    EXPECT_EQ(stored + refused, 8u);
    std::printf("fault injection: %zu saves stored, %zu refused\n", stored, refused);
}

TEST_P(ToolCell, TheTrackerDropsAndComesBack) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    tracker({{"type", "sim_drop"}, {"seconds", 2.0}});
    press(pins::grasp_button);
    ASSERT_TRUE(led(handler_tool::colour::cyan));
    press(pins::save_button);
    ASSERT_TRUE(led(handler_tool::colour::red)) << "tracker silent";
    EXPECT_EQ(grasps(), 0u);
    press(pins::grasp_button);
    ASSERT_TRUE(led(handler_tool::colour::white));
    // Back after 2 s, and reconnected by the plugin on its own (its back-off is at most 2 s): a save succeeds again.
    // Saves that come before the reconnection are refused like the first; 30 s bounds a plugin that never comes back.
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    bool stored = false;
    while (!stored && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(500ms);
        press(pins::grasp_button);
        ASSERT_TRUE(led(handler_tool::colour::cyan));
        press(pins::save_button);
        stored = cell_.tool().wait_for(
                     [](const grasp::cell::OutputLevels& l) {
                         return l.led == handler_tool::colour::green || l.led == handler_tool::colour::red;
                     },
                     5s) &&
                 tool().levels().led == handler_tool::colour::green;
        press(pins::grasp_button);  // back to Running, from Success or Error
        ASSERT_TRUE(led(handler_tool::colour::white));
    }
    EXPECT_TRUE(stored) << status().dump(2);
    EXPECT_EQ(grasps(), 1u);
}

TEST_P(ToolCell, TheSerialCableIsPulledAndPluggedBackIn) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    unplug_tool();
    ASSERT_TRUE(cell::eventually([&] { return !status()["tool"]["connected"].get<bool>(); }, 5s));
    EXPECT_NE(status()["problem"].get<std::string>().find("tool"), std::string::npos) << status().dump(2);
    plug_tool();  // a fresh tool: it restarts in Waiting server, and graspd starts it again
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    ASSERT_NO_FATAL_FAILURE(teach_one());
    EXPECT_EQ(grasps(), 1u);
}

TEST_F(Cell, SigtermRunsTheTerminatorsAndEndsTheExecutors) {
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    EXPECT_TRUE(cell::port_open(tracker_port_));
    daemon().stop(10s);
    EXPECT_EQ(daemon().exit_status(), 0);
    EXPECT_TRUE(std::filesystem::exists(dir() / "terminated")) << "the terminator ran";
    EXPECT_TRUE(cell::eventually([&] { return !cell::port_open(tracker_port_); }, 3s))
        << "the executor ended with graspd";
}

// The object localised by the tracker too (a second marker): hidden when the operator saves, the save is refused
// for the object, nothing is stored, and the next save once it is seen again is stored.
TEST_F(Cell, AnObjectNotFoundAtSaveIsRefusedForTheObjectAndStoresNothing) {
    write("object_tracker.yaml", "port: " + std::to_string(tracker_port_) + "\nmarker: object\n");
    std::string config = config_;
    const auto replace = [&config](const std::string& from, const std::string& to) {
        ASSERT_NE(config.find(from), std::string::npos) << from;
        config.replace(config.find(from), from.size(), to);
    };
    replace("--pose '0.5 0.1 0.3 0 0 0 1'", "--marker tool --marker object --pose '0.5 0.1 0.3 0 0 0 1'");
    replace("plugin_name: static_pose\n    plugin_config_file: object.yaml",
            "plugin_name: stereo_tracker_tcp\n    plugin_config_file: object_tracker.yaml");
    write("graspd.yaml", config);
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_NO_FATAL_FAILURE(wait_teaching());
    tracker({{"type", "sim_set"}, {"marker", "object"}, {"visible", false}});
    press(pins::grasp_button);
    ASSERT_TRUE(led(handler_tool::colour::cyan));
    press(pins::save_button);
    ASSERT_TRUE(led(handler_tool::colour::red)) << status().dump(2);
    EXPECT_EQ(grasps(), 0u);
    bool for_the_object = false;
    const json events = get(port_, "/events").body["events"];
    for (const json& e : events) {
        for_the_object =
            for_the_object || (e["event"] == "save_refused" && e.value("reason", "") == "object not found");
    }
    EXPECT_TRUE(for_the_object) << events.dump(2);
    EXPECT_FALSE(std::filesystem::exists(dir() / "session" / "dataset.yaml") &&
                 !dataset::load_dataset(dir() / "session" / "dataset.yaml").candidates.empty());
    press(pins::grasp_button);  // Error → Running
    ASSERT_TRUE(led(handler_tool::colour::white));
    tracker({{"type", "sim_set"}, {"marker", "object"}, {"visible", true}});
    ASSERT_NO_FATAL_FAILURE(teach_one());
    EXPECT_EQ(grasps(), 1u);
}

TEST_F(Cell, ALocaliserThatNeverGetsReadyIsFatalAndNamed) {
    write("tracker.yaml", "port: " + std::to_string(cell::unassigned_port()) + "\n");  // nothing listens there
    std::string config = config_;
    config.replace(config.find("ready_timeout_s: 10"), 19, "ready_timeout_s: 1");
    write("graspd.yaml", config);
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    ASSERT_TRUE(cell::eventually([&] { return !daemon().running(); }, 15s));
    EXPECT_EQ(daemon().exit_status(), 1);
    EXPECT_TRUE(std::filesystem::exists(dir() / "terminated")) << "terminators run after a fatal error too";
}

TEST_F(Cell, ABadConfigurationNamesFileLineAndKey) {
    write("graspd.yaml",
          "tool:\n  device: /dev/null\n  gripper_type: 7\nlocalisation: {}\nteaching:\n  output_dir: s\n");
    const ProcessResult r =
        run_process({(harness::build_dir() / "bin" / "graspd").string(), "--config", (dir() / "graspd.yaml").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(
        r.standard_error.find("graspd.yaml:3:17: error: tool/gripper_type: 7 is not a gripper type of the registry"),
        std::string::npos)
        << r.standard_error;
    EXPECT_NE(r.standard_error.find("localisation/tool"), std::string::npos) << r.standard_error;
    std::string open_to_all = config_;
    open_to_all.replace(open_to_all.find("api:\n  port: 0\n"), 15, "api:\n  port: 0\n  address: 0.0.0.0\n");
    write("graspd.yaml", open_to_all);
    const ProcessResult no_token =
        run_process({(harness::build_dir() / "bin" / "graspd").string(), "--config", (dir() / "graspd.yaml").string()});
    EXPECT_EQ(no_token.exit_code, 2);
    EXPECT_NE(no_token.standard_error.find("needs api/token"), std::string::npos) << no_token.standard_error;
}

// Usage errors are exit code 2, as for grasp (CLI11's own codes, 105 and up, mean nothing to a service manager).
TEST_F(Cell, UsageErrorsExitWithTwoAndSayWhy) {
    const std::string graspd = harness::program("graspd").string();
    const ProcessResult unknown = run_process({graspd, "--config", (dir() / "graspd.yaml").string(), "--colour"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.standard_error.find("--colour"), std::string::npos) << unknown.standard_error;
    const ProcessResult missing = run_process({graspd});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.standard_error.find("--config is required"), std::string::npos) << missing.standard_error;
    const ProcessResult absent = run_process({graspd, "--config", (dir() / "absent.yaml").string()});
    EXPECT_EQ(absent.exit_code, 2);
    EXPECT_NE(absent.standard_error.find("absent.yaml"), std::string::npos) << absent.standard_error;
    EXPECT_EQ(run_process({graspd, "--help"}).exit_code, 0);
}

TEST_F(Cell, WithATokenEveryRequestMustCarryIt) {
    write("graspd.yaml", config_ + "  token: s3cret\n");
    ASSERT_NO_FATAL_FAILURE(start_daemon());
    EXPECT_EQ(web::http_call(port_, "GET", "/status").status, 401u);
    EXPECT_EQ(web::http_call(port_, "GET", "/status", "", "wrong").status, 401u);
    EXPECT_EQ(web::http_call(port_, "GET", "/status", "", "s3cret").status, 200u);
    EXPECT_THROW(EventClient{port_}, boost::system::system_error) << "the event stream needs the token too";
    EventClient events(port_, "s3cret");
    EXPECT_FALSE(events.next().is_null());
}

}  // namespace

namespace {

// What the demo costs in time it prints itself (and docs/performance.md records); here only what it does.
TEST(Demo, TeachesPostProcessesAndSelectsOnTheRealFirmware) {
    grasp::harness::TemporaryFolder folder;
    const grasp::ProcessResult r = grasp::run_process(
        {(grasp::harness::build_dir() / "bin" / "grasp").string(), "demo", "--keep", (folder.path() / "demo").string()},
        {std::chrono::seconds(110), {}});
    ASSERT_TRUE(r.succeeded()) << r.describe_end() << "\n" << r.standard_output << r.standard_error;
    EXPECT_NE(r.standard_output.find("the real firmware"), std::string::npos) << r.standard_output;
    EXPECT_NE(r.standard_output.find("refused (tool pose: the tool moved"), std::string::npos) << r.standard_output;
    EXPECT_NE(r.standard_output.find("cancelled by holding save"), std::string::npos) << r.standard_output;
    EXPECT_NE(r.standard_output.find("4 grasps taught and kept"), std::string::npos) << r.standard_output;
    const auto taught = grasp::dataset::load_dataset(folder.path() / "demo" / "taught" / "file_0.yaml");
    EXPECT_EQ(taught.candidates.size(), 4u);
    const auto processed = grasp::dataset::load_dataset(folder.path() / "demo" / "postprocessed.yaml");
    EXPECT_EQ(processed.candidates.size(), 8u) << "each taught grasp and its 180° TCP twin";
    std::ifstream selection(folder.path() / "demo" / "selection.json");
    const nlohmann::json answer = nlohmann::json::parse(selection);
    EXPECT_TRUE(answer["feasible"].get<bool>()) << answer.dump(2);
}

}  // namespace
