// The teaching session on its own: real localisation plugins (static_pose; stereo_tracker_tcp against a port nobody
// listens on), a real journal and export in a temporary folder, a real event loop and worker pool. Only the tool's
// side is a record of what the session sent it.
#include <grasp/daemon/hub_session_events.hpp>
#include <grasp/daemon/teaching_session.hpp>

#include <grasp/web/event_hub.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/teaching/journal.hpp>

#include "builtin_localisers.hpp"
#include "plugin_harness.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <future>

#include <sys/resource.h>

namespace {

namespace fs = std::filesystem;
using grasp::daemon::testing::builtin_localisers;
namespace asio = boost::asio;
namespace hp = handler_protocol;
using grasp::daemon::SessionPhase;
using grasp::daemon::TeachingSession;
using grasp::tool_link::ToolEvent;

grasp::daemon::LocaliserConfig static_pose(const std::string& role, std::vector<double> position,
                                           std::vector<double> orientation) {
    grasp::daemon::LocaliserConfig config;
    config.role = role;
    config.plugin = *builtin_localisers().find("static_pose");
    config.plugin_config = {{"position", position}, {"orientation", orientation}};
    return config;
}

// A port that was free a moment ago: connections to it are refused.
unsigned short closed_port() {
    asio::io_context io;
    asio::ip::tcp::acceptor acceptor(io, {asio::ip::address_v4::loopback(), 0});
    return acceptor.local_endpoint().port();
}

struct Message {
    uint8_t type;
    std::vector<uint8_t> payload;
    bool answered_at_once;
    std::size_t candidates_on_disk;  // in the export when the message was sent
};

// The tool's side: every message the session sends, with what the export held at that moment.
class RecordedTool final : public grasp::daemon::ToolPort {
public:
    explicit RecordedTool(fs::path export_file) : export_file_(std::move(export_file)) {}
    void send(uint8_t type, const std::vector<uint8_t>& payload) override { record(type, payload, false); }
    void answer(uint8_t type, const std::vector<uint8_t>& payload) override { record(type, payload, true); }
    std::vector<Message> messages;

private:
    void record(uint8_t type, const std::vector<uint8_t>& payload, bool now) {
        const std::size_t on_disk =
            fs::is_regular_file(export_file_) ? grasp::dataset::load_dataset(export_file_).candidates.size() : 0;
        messages.push_back({type, payload, now, on_disk});
    }
    fs::path export_file_;
};

class Teaching : public ::testing::Test {
protected:
    Teaching() {
        config.output_dir = folder.path() / "session";
        config.dataset_file = folder.path() / "session" / "taught.yaml";
        config.tool.device = "/dev/ttyTEST";
        config.tool.gripper_type = 2;
        config.tool.gripper_parameters = {0.03, 0.02, 0.03};
        config.tool_localiser = static_pose("tool", {0.5, 0.1, 0.4}, {1, 0, 0, 0});
        config.object_localiser = static_pose("object", {0.5, 0.0, 0.02}, {0, 0, 0, 1});
        fs::create_directories(config.output_dir);
    }

    // Relative paths in a localiser's configuration resolve in the test's folder.
    void start_builtin_localisers() {
        config.tool_localiser.config_dir = config.object_localiser.config_dir = folder.path();
        tool_localiser = std::make_unique<grasp::daemon::Localiser>(config.tool_localiser);
        object_localiser = std::make_unique<grasp::daemon::Localiser>(config.object_localiser);
        tool_localiser->start();
        object_localiser->start();
    }

    // A session whose localisers have started; `ready` also takes it to teaching.
    std::unique_ptr<TeachingSession> open_session(bool ready = true) {
        start_builtin_localisers();
        auto session = std::make_unique<TeachingSession>(config, *tool_localiser, *object_localiser, io, workers,
                                                         exporter, tool, session_events);
        session->open();
        if (ready) session->localisers_ready();
        return session;
    }

    // Runs the loop until the tool has been sent `count` messages (or 20 s pass).
    void run_until_sent(std::size_t count) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (tool.messages.size() < count && std::chrono::steady_clock::now() < deadline) {
            io.restart();
            io.run_for(std::chrono::milliseconds(10));
        }
        ASSERT_GE(tool.messages.size(), count);
    }

    // Runs the loop until `done` (or 20 s pass).
    void run_until(const std::function<bool()>& done) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (!done() && std::chrono::steady_clock::now() < deadline) {
            io.restart();
            io.run_for(std::chrono::milliseconds(10));
        }
        ASSERT_TRUE(done());
    }

    const Message& last() const { return tool.messages.back(); }

    // What a restart would resume with.
    bool teaching_journal_holds(std::size_t grasps) const {
        return grasp::teaching::Journal(config.output_dir / "journal.jsonl").grasps().size() == grasps;
    }

    std::vector<std::string> events_of_kind(const std::string& kind) const {
        std::vector<std::string> texts;
        for (const auto& e : events.backlog()) {
            if (e.value("event", "") == kind) texts.push_back(e.value("message", ""));
        }
        return texts;
    }

    grasp::harness::TemporaryFolder folder;
    grasp::daemon::DaemonConfig config;
    asio::io_context io;
    asio::thread_pool workers{2};
    asio::thread_pool exporter{1};
    grasp::web::EventHub events;
    grasp::daemon::HubSessionEvents session_events{events};
    RecordedTool tool{folder.path() / "session" / "taught.yaml"};
    std::unique_ptr<grasp::daemon::Localiser> tool_localiser, object_localiser;
};

ToolEvent state_report(uint8_t state) {
    ToolEvent e(ToolEvent::Kind::state_report);
    e.state = state;
    return e;
}

TEST_F(Teaching, AConnectedToolWaitingForTheServerIsStartedWithTheGrippersType) {
    const auto session = open_session();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    ASSERT_EQ(tool.messages.size(), 1u);
    EXPECT_EQ(last().type, hp::type::get_state);
    session->on_tool_event(state_report(hp::state::waiting_server));
    EXPECT_EQ(last().type, hp::type::start);
    EXPECT_EQ(last().payload, std::vector<uint8_t>{2});
    EXPECT_EQ(session->status()["tool"]["state"], "waiting server");
}

// On a restart the tool is connected before the localisers are ready, so its state is asked for twice and it
// reports Waiting server twice: one start, or the second is refused ("tool refused message 2 (start)").
TEST_F(Teaching, AToolReportingWaitingTwiceIsStartedOnce) {
    const auto session = open_session(false);
    session->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    session->localisers_ready();
    session->on_tool_event(state_report(hp::state::waiting_server));
    session->on_tool_event(state_report(hp::state::waiting_server));
    const auto starts = std::count_if(tool.messages.begin(), tool.messages.end(),
                                      [](const Message& m) { return m.type == hp::type::start; });
    EXPECT_EQ(starts, 1);
    session->on_tool_event(state_report(hp::state::running));
    session->on_tool_event(state_report(hp::state::waiting_server));  // reset by the operator: started again
    EXPECT_EQ(last().type, hp::type::start);
}

TEST_F(Teaching, ASavedGraspIsInTheJournalAndTheExportBeforeTheToolHearsSuccess) {
    const auto session = open_session();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(1);
    EXPECT_EQ(last().type, hp::type::save_result);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}));
    EXPECT_TRUE(last().answered_at_once);
    EXPECT_EQ(last().candidates_on_disk, 1u) << "the export held the grasp when the tool was told";

    ASSERT_EQ(session->grasps().size(), 1u);
    const grasp::dataset::Candidate& taught = session->grasps()[0].candidate;
    // The grasp in the object frame: the tool 0.1 m along y and 0.38 m above the object, turned about x.
    EXPECT_TRUE(taught.pose.position.isApprox(Eigen::Vector3d(0.0, 0.1, 0.38), 1e-12));
    EXPECT_NEAR(std::abs(taught.pose.orientation.x()), 1.0, 1e-12);
    EXPECT_EQ(taught.gripper_type, 2);
    EXPECT_EQ(taught.method_type, 2) << "mimic";
    EXPECT_EQ(taught.gripper_parameters, config.tool.gripper_parameters);
    EXPECT_EQ(session->status()["save_to_ack_latency"]["count"], 1);
    EXPECT_EQ(events_of_kind("grasp_taught").size(), 1u);

    // A second session on the same folder resumes with it.
    auto resumed = std::make_unique<TeachingSession>(config, *tool_localiser, *object_localiser, io, workers, exporter,
                                                     tool, session_events);
    resumed->open();
    EXPECT_EQ(resumed->grasps().size(), 1u);
    EXPECT_EQ(events_of_kind("resumed").size(), 1u);
}

TEST_F(Teaching, SavesAreRefusedUntilBothLocalisersAreReadyAndWhileOneIsInProgress) {
    const auto session = open_session(false);
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    ASSERT_EQ(tool.messages.size(), 1u) << "refused at once, without acquiring";
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::error, hp::reason::internal}));
    EXPECT_EQ(events_of_kind("save_refused").back(), "not teaching (waiting_for_localisers)");

    session->localisers_ready();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    ASSERT_EQ(tool.messages.size(), 2u);
    EXPECT_EQ(events_of_kind("save_refused").back(), "a save is in progress");
    run_until_sent(3);
    EXPECT_EQ(last().payload[0], hp::result::success);
    EXPECT_EQ(session->grasps().size(), 1u);
}

TEST_F(Teaching, AToolPoseThatCannotBeHadIsAnsweredTrackerSilentAndStoresNothing) {
    config.tool_localiser.plugin = *builtin_localisers().find("stereo_tracker_tcp");
    config.tool_localiser.plugin_config = {{"port", closed_port()}};
    config.tool_localiser.timeout_s = 0.3;
    const auto session = open_session();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(1);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::error, hp::reason::tracker_silent}));
    EXPECT_TRUE(session->grasps().empty());
    EXPECT_EQ(last().candidates_on_disk, 0u);
}

TEST_F(Teaching, CancelRemovesTheLastGraspDurablyAndRefusesWhenThereIsNone) {
    const auto session = open_session();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::cancel_request));
    EXPECT_EQ(last().type, hp::type::cancel_result);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::error, hp::reason::nothing_to_cancel}));

    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(2);
    session->on_tool_event(ToolEvent(ToolEvent::Kind::cancel_request));
    run_until_sent(3);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}));
    EXPECT_EQ(last().candidates_on_disk, 0u) << "the export lost the grasp before the tool was told";
    EXPECT_TRUE(session->grasps().empty());
    EXPECT_EQ(events_of_kind("grasp_removed").back(), "grasp 1 removed by the tool's cancel");
}

// The tool's cancel removes the grasp its own save made, the GUI's Undo only a grasp placed by hand: neither
// removes the other's work because it happens to be last (issue: an Undo meant for a manual grasp took the
// operator's, and the operator's cancel then took the manual one, and nobody was told).
TEST_F(Teaching, CancelAndUndoEachRemoveOnlyTheirOwnGrasp) {
    using grasp::daemon::GraspRemover;
    const auto session = open_session();
    session->add_manual_grasp(grasp::geometry::Pose{}, {});
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(1);
    ASSERT_EQ(session->grasps().size(), 2u);
    const auto undo = session->remove_last_grasp(GraspRemover::gui_undo);
    EXPECT_FALSE(undo.removed) << "the operator's grasp is not the GUI's to undo";
    EXPECT_NE(undo.refusal.find("taught with the handler tool"), std::string::npos) << undo.refusal;
    EXPECT_EQ(session->grasps().size(), 2u);

    session->on_tool_event(ToolEvent(ToolEvent::Kind::cancel_request));  // the operator's own: removed
    run_until_sent(2);
    EXPECT_EQ(last().type, hp::type::cancel_result);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}));
    ASSERT_EQ(session->grasps().size(), 1u);
    session->on_tool_event(ToolEvent(ToolEvent::Kind::cancel_request));  // the manual one is not the tool's
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::error, hp::reason::nothing_to_cancel}));
    ASSERT_EQ(session->grasps().size(), 1u);
    EXPECT_EQ(session->grasps()[0].candidate.method_type, 0) << "the manual grasp is kept";

    EXPECT_TRUE(session->remove_last_grasp(GraspRemover::gui_undo).removed);
    EXPECT_TRUE(session->grasps().empty());
    EXPECT_EQ(events_of_kind("grasp_removed").back(), "grasp 1 removed by the GUI's undo");
}

// Each change rewrote and fsynced the whole dataset on the event loop: 40 manual grasps of a large dataset slowed
// /status to 0.9 s and a tool's save to 1 s. The export now runs on its own worker; here that worker is held up (a
// slow disk), and the loop goes on: grasps are added and journaled, /status answers, and only the tool's answer,
// which promises that the export holds the grasp, waits for it.
TEST_F(Teaching, ASlowExportHoldsUpOnlyTheAnswerThatWaitsForIt) {
    const auto session = open_session();
    std::promise<void> disk_free;
    asio::post(exporter, [released = disk_free.get_future().share()] { released.wait(); });
    for (int i = 0; i < 3; ++i) session->add_manual_grasp(grasp::geometry::Pose{}, {});
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until([&] { return session->grasps().size() == 4u; });
    EXPECT_EQ(session->status()["grasps"], 4) << "the loop answers while the export waits";
    io.restart();
    io.run_for(std::chrono::milliseconds(200));
    EXPECT_TRUE(tool.messages.empty()) << "the tool hears success only once the export holds its grasp";
    EXPECT_TRUE(teaching_journal_holds(4)) << "every change is durable meanwhile";

    disk_free.set_value();
    run_until_sent(1);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}));
    EXPECT_EQ(last().candidates_on_disk, 4u) << "changes made while an export ran went into the next one";
}

// 150,000 DOFs for a one-DOF gripper were journaled and exported, and every add rewrote the whole dataset.
TEST_F(Teaching, AManualGraspWithMoreDofsThanTheGripperHasIsRefused) {
    config.gui.registry = grasp::dataset::Registry::load(grasp::harness::source_dir() / "configs" / "registry.yaml");
    config.tool.gripper_type = 1;
    config.tool.gripper_parameters = {125, 0.085, 0.05, 0.04, 0.05, 3};
    const auto session = open_session();
    EXPECT_THROW(session->add_manual_grasp(grasp::geometry::Pose{}, std::vector<double>(150000, 0.1)),
                 std::invalid_argument);
    EXPECT_THROW(session->add_manual_grasp(grasp::geometry::Pose{}, {0.1, 0.2}), std::invalid_argument)
        << "the registry's parallel_two_finger has one DOF joint";
    EXPECT_TRUE(session->grasps().empty());
    session->add_manual_grasp(grasp::geometry::Pose{}, {0.1});
    EXPECT_EQ(session->grasps().size(), 1u);
}

// The export is a copy of the journal: when it cannot be written the tool still hears what the journal holds (a
// save that is stored is a success, a cancel that is journaled too), and the failure shows in /status until an
// export works again.
TEST_F(Teaching, AFailingExportNeitherRefusesAStoredSaveNorKeepsACancelledOne) {
    const auto session = open_session();
    fs::remove(config.dataset_file);
    fs::create_directories(config.dataset_file);  // in the way: the export cannot replace a folder
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(1);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}))
        << "the journal has the grasp: after a restart it is there, so the tool must not be told it failed";
    EXPECT_EQ(session->grasps().size(), 1u);
    const std::string problem = session->status()["export_problem"];
    EXPECT_NE(problem.find("the export after grasp 1 failed (the journal has it)"), std::string::npos) << problem;
    EXPECT_EQ(events_of_kind("export_failed").size(), 1u);

    session->on_tool_event(ToolEvent(ToolEvent::Kind::cancel_request));
    run_until_sent(2);
    EXPECT_EQ(last().type, hp::type::cancel_result);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}))
        << "the removal is journaled: it is a success";
    EXPECT_TRUE(session->grasps().empty());
    EXPECT_TRUE(teaching_journal_holds(0));

    fs::remove(config.dataset_file);
    std::optional<std::string> problem_after;
    session->export_now([&](const std::string& p) { problem_after = p; });
    run_until([&] { return problem_after.has_value(); });
    EXPECT_EQ(problem_after, "");
    EXPECT_EQ(session->status()["export_problem"], "");
    EXPECT_EQ(events_of_kind("export_recovered").size(), 1u);
    EXPECT_TRUE(grasp::dataset::load_dataset(config.dataset_file).candidates.empty());
}

// The journal cannot take the grasp (the disk full; here a file size limit cuts the write short): the tool hears
// "storage failed", nothing is stored, and once the disk has room again the next save is stored and the journal
// reads back whole.
TEST_F(Teaching, AJournalThatCannotBeWrittenRefusesTheSaveAndKeepsWhatItHad) {
    const auto session = open_session();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(1);
    ASSERT_EQ(last().payload[0], hp::result::success);
    const auto journal = config.output_dir / "journal.jsonl";
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit old_limit{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    rlimit limit = old_limit;
    limit.rlim_cur = fs::file_size(journal) + 40;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limit), 0);
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(2);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    std::signal(SIGXFSZ, old_handler);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::error, hp::reason::storage_failed}));
    EXPECT_EQ(session->grasps().size(), 1u);
    ASSERT_FALSE(events_of_kind("save_refused").empty());
    EXPECT_NE(events_of_kind("save_refused").back().find("storage failed: cannot write the journal"), std::string::npos)
        << events_of_kind("save_refused").back();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(3);
    EXPECT_EQ(last().payload[0], hp::result::success);
    EXPECT_TRUE(teaching_journal_holds(2)) << "the journal reads back with both stored grasps";
}

// The cable is pulled (or graspd restarted) between the save request and its answer: the tool reconnects still
// Saving, its LED blinking blue and both buttons dead, until it hears an answer.
TEST_F(Teaching, AToolThatReconnectsStillSavingGetsTheAnswerItMissed) {
    const auto session = open_session();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    session->on_tool_event(state_report(hp::state::saving));
    EXPECT_EQ(last().type, hp::type::save_result) << "no save this session knows of: refused, to be repeated";
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::error, hp::reason::internal}));

    session->on_tool_event(ToolEvent(ToolEvent::Kind::save_request));
    run_until_sent(3);
    ASSERT_EQ(last().payload[0], hp::result::success);
    session->on_tool_event(ToolEvent(ToolEvent::Kind::link_lost));  // the answer may not have arrived
    session->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    const std::size_t before = tool.messages.size();
    session->on_tool_event(state_report(hp::state::saving));
    ASSERT_GT(tool.messages.size(), before);
    EXPECT_EQ(last().type, hp::type::save_result);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}))
        << "the grasp is stored: the tool hears success again";
    EXPECT_EQ(session->grasps().size(), 1u);

    const std::size_t settled = tool.messages.size();
    session->on_tool_event(state_report(hp::state::saving));  // a report on the same connection: a new save
    EXPECT_EQ(tool.messages.size(), settled) << "only the first report after a connection is resolved";
}

// graspd journaled a grasp and was killed before the tool heard: the next graspd finds the change unanswered in
// the journal and tells the waiting tool success, which is what the journal (and the export) hold.
TEST_F(Teaching, AfterARestartAToolStillSavingHearsWhatTheJournalHolds) {
    {
        grasp::teaching::Journal journal(config.output_dir / "journal.jsonl");
        grasp::teaching::TaughtGrasp taught;
        taught.candidate.gripper_type = 2;
        journal.add(taught);  // and no answer recorded: killed here
    }
    const auto session = open_session();
    ASSERT_EQ(session->grasps().size(), 1u);
    session->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    session->on_tool_event(state_report(hp::state::saving));
    EXPECT_EQ(last().type, hp::type::save_result);
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::success, hp::reason::none}));
    EXPECT_EQ(events_of_kind("answer_recovered").size(), 1u);
    EXPECT_FALSE(grasp::teaching::Journal(config.output_dir / "journal.jsonl").unanswered())
        << "answered now: a third graspd would not answer it again";

    // Answered, then killed while the next save was acquiring: that save was never stored, so it is refused.
    auto restarted = std::make_unique<TeachingSession>(config, *tool_localiser, *object_localiser, io, workers,
                                                       exporter, tool, session_events);
    restarted->open();
    restarted->localisers_ready();
    restarted->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    restarted->on_tool_event(state_report(hp::state::saving));
    EXPECT_EQ(last().payload, (std::vector<uint8_t>{hp::result::error, hp::reason::internal}));
    EXPECT_EQ(restarted->grasps().size(), 1u);
}

TEST_F(Teaching, StoppingResetsTheToolAndStartingAsksItsStateAgain) {
    const auto session = open_session();
    EXPECT_EQ(session->stop_teaching(), SessionPhase::stopped);
    EXPECT_EQ(last().type, hp::type::reset);
    session->on_tool_event(state_report(hp::state::waiting_server));
    EXPECT_EQ(last().type, hp::type::reset) << "a stopped session does not start the tool";
    EXPECT_EQ(session->resume_teaching(), SessionPhase::teaching);
    EXPECT_EQ(last().type, hp::type::get_state);
    session->end();
    EXPECT_EQ(session->resume_teaching(), SessionPhase::stopping) << "the end is final";
}

TEST_F(Teaching, ALostOrClosedLinkShowsTheToolDisconnected) {
    const auto session = open_session();
    session->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    EXPECT_TRUE(session->status()["tool"]["connected"].get<bool>());
    ToolEvent lost(ToolEvent::Kind::link_lost);
    lost.detail = "nothing heard for 1 s";
    session->on_tool_event(lost);
    EXPECT_EQ(session->status()["tool"]["state"], "disconnected");
    EXPECT_EQ(events_of_kind("tool_lost").back(),
              "tool link lost: nothing heard for 1 s; teaching resumes when it is back");
    session->on_tool_event(ToolEvent(ToolEvent::Kind::connected));
    session->tool_closed();
    EXPECT_FALSE(session->status()["tool"]["connected"].get<bool>());
}

}  // namespace
