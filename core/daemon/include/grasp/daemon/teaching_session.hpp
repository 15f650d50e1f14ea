// The teaching half of graspd (docs/domain.md §4, thesis §4.1.3): the handler tool's events drive a mimic-grasping
// session. A save request acquires the tool's and the object's poses (on a worker: seconds), then the grasp goes into
// the journal (fsync) and the exported dataset (atomic rename) before the tool hears "success"; a cancel removes the
// last grasp the same way. The export is written on a worker of its own, one at a time, so that a large dataset never
// holds up the event loop (the API, /status, the tool's link); a change made while one runs goes into the next.
// Everything else runs on the daemon's event loop, which is the only thread that calls it.
#pragma once

#include <grasp/daemon/config.hpp>
#include <grasp/daemon/localiser.hpp>
#include <grasp/daemon/session_events.hpp>
#include <grasp/daemon/session_phase.hpp>
#include <grasp/teaching/journal.hpp>
#include <grasp/tool_link/host_link.hpp>

#include <boost/asio/io_context.hpp>
#include <boost/asio/thread_pool.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace grasp::daemon {

// The tool cannot do what was asked now (not connected, or in a state that does not allow it).
struct ToolNotReady : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Where the session's messages to the tool go; the daemon's serial link, or a test's record of them.
class ToolPort {
public:
    virtual ~ToolPort() = default;
    // Queues a message (a no-op while no tool is connected).
    virtual void send(uint8_t type, const std::vector<uint8_t>& payload) = 0;
    // Queues an answer the operator waits for and writes it at once.
    virtual void answer(uint8_t type, const std::vector<uint8_t>& payload) = 0;
};

// Who removes a grasp decides which grasp that may be: the tool's cancel undoes the grasp its own save made, the GUI's
// Undo a grasp placed by hand; neither takes the other's because it happens to be last.
enum class GraspRemover { tool_cancel, gui_undo };
const char* to_string(GraspRemover remover);  // "the tool's cancel"

// What a removal did: the grasp it removed, or why it removed none.
struct GraspRemoval {
    std::optional<teaching::TaughtGrasp> removed;
    std::string refusal;
};

class TeachingSession {
public:
    // The references must outlive the session; `workers` runs pose acquisitions, `io` the rest.
    // `exporter`: a pool of one thread, joined by the owner before the session goes (then flush_export()).
    TeachingSession(const DaemonConfig& config, Localiser& tool_pose, Localiser& object_pose,
                    boost::asio::io_context& io, boost::asio::thread_pool& workers, boost::asio::thread_pool& exporter,
                    ToolPort& tool, SessionEvents& events);
    ~TeachingSession();

    // Opens (or resumes) the journal in the output folder and writes the export. Throws when either fails.
    void open();

    void on_tool_event(const tool_link::ToolEvent& event);
    // The serial device went away (unplugged, or the link closed it); a later `connected` event brings it back.
    void tool_closed() { tool_connected_ = false; }

    // Both localisers answered: from waiting_for_localisers to teaching.
    void localisers_ready();
    // POST /session/stop and /session/start: pause and resume teaching (the tool waits for the server meanwhile).
    SessionPhase stop_teaching();
    SessionPhase resume_teaching();
    // The daemon is ending: no save or reconnection starts after this.
    void end();

    // Removes the last grasp when it is `by`'s to remove (see GraspRemover). The journal first, then the export:
    // the removal is durable before anyone is told; `exported` runs on the loop once an export without it is done.
    // Throws when the journal fails; a failed export is only reported (status()'s export_problem), as the journal
    // has the change.
    GraspRemoval remove_last_grasp(GraspRemover by, std::function<void()> exported = {});
    // A candidate placed by hand (the GUI's manual feeder, POST /grasps/manual): method type manual, the tool's
    // gripper type and parameters, journaled and exported like a taught grasp. Throws std::invalid_argument for what
    // the registry refuses (more DOFs than the type has), anything else when the journal refuses it.
    const teaching::TaughtGrasp& add_manual_grasp(const geometry::Pose& in_object, std::vector<double> dofs);
    // The firmware window: an output test (LED colour, relay mask; only in Running) and the tool's timings. Throw
    // ToolNotReady when the tool cannot take them now.
    void test_tool_outputs(uint8_t led, uint8_t relays);
    void configure_tool(const handler_protocol::Configuration& timings);
    // POST /export: rewrites dataset_file from the journal; `done` runs on the loop with the problem, empty when the
    // export was written.
    void export_now(std::function<void(const std::string& problem)> done);
    // After the exporter was joined: writes the export that a change queued and shutdown kept from running.
    void flush_export();

    SessionPhase phase() const { return phase_; }
    const std::vector<teaching::TaughtGrasp>& grasps() const;
    // The session's part of GET /status: phase, tool, grasps, dataset_file, journal_file, export_problem,
    // save_to_ack_latency.
    nlohmann::json status() const;

private:
    void begin_save();
    void finish_save(std::chrono::steady_clock::time_point requested, const Localiser::Outcome& tool_pose,
                     const Localiser::Outcome& object_pose);
    void cancel_last();
    void write_export();
    void export_after(const std::string& change, std::function<void()> exported = {});
    void start_export();
    void finish_export(const std::string& error);
    void mark_answered();
    void answer(uint8_t type, uint8_t result, uint8_t reason);
    void refuse(uint8_t type, uint8_t reason);
    void resolve_pending_answer(uint8_t state);
    void note(SessionEvent kind, const std::string& text, nlohmann::json data = nlohmann::json::object());

    const DaemonConfig& config_;
    Localiser& tool_pose_;
    Localiser& object_pose_;
    boost::asio::io_context& io_;
    boost::asio::thread_pool& workers_;
    boost::asio::thread_pool& exporter_;
    ToolPort& tool_;
    SessionEvents& events_;
    std::unique_ptr<teaching::Journal> journal_;
    SessionPhase phase_ = SessionPhase::waiting_for_localisers;
    bool saving_ = false;
    bool tool_connected_ = false;
    bool start_sent_ = false;            // since the tool last reported a state other than Waiting server
    std::optional<uint8_t> tool_state_;  // as the tool last reported it on this connection
    tool_link::FirmwareInfo firmware_;
    std::vector<double> save_ack_ms_;
    std::string export_problem_;  // why dataset_file lags the journal; empty when it does not
    // The export being written and the one queued behind it: the change each is for, and who waits for it.
    struct ExportBatch {
        std::string change;
        std::vector<std::function<void()>> exported;
    };
    std::optional<ExportBatch> running_export_, next_export_;
    bool answer_waits_for_export_ = false;  // the tool's answer to a cancel is sent once the export is written
    std::shared_ptr<void> lifetime_ = std::make_shared<int>(0);  // expires with the session, on the loop
    struct Answer {
        uint8_t type, result, reason;
    };
    std::optional<Answer> last_answer_;  // the last save or cancel answer, for a tool that reconnects without it
};

}  // namespace grasp::daemon
