#include <grasp/daemon/teaching_session.hpp>
#include <grasp/sdk/registry.hpp>

#include <grasp/dataset/io.hpp>
#include <grasp/geometry/pose.hpp>

#include <boost/asio/post.hpp>
#include <spdlog/spdlog.h>

namespace grasp::daemon {

namespace asio = boost::asio;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// Where the registry does not name a type's DOF joints: more than any hand has (a Robotiq 3-finger has 11 joints).
constexpr std::size_t max_dofs = 32;

// The hello_reply's capability bits (docs/protocol/handler-tool.md §3).
json capability_names(uint16_t capabilities) {
    static const char* const names[] = {"two-finger relay", "suction relay", "configurable timings", "output test"};
    json out = json::array();
    for (unsigned bit = 0; bit < 4; ++bit) {
        if (capabilities & (1u << bit)) out.push_back(names[bit]);
    }
    return out;
}

}  // namespace

TeachingSession::TeachingSession(const DaemonConfig& config, Localiser& tool_pose, Localiser& object_pose,
                                 asio::io_context& io, asio::thread_pool& workers, asio::thread_pool& exporter,
                                 ToolPort& tool, SessionEvents& events) :
    config_(config),
    tool_pose_(tool_pose),
    object_pose_(object_pose),
    io_(io),
    workers_(workers),
    exporter_(exporter),
    tool_(tool),
    events_(events) {}

TeachingSession::~TeachingSession() = default;

void TeachingSession::note(SessionEvent kind, const std::string& text, json data) {
    events_.announce(kind, text, std::move(data));
}

void TeachingSession::open() {
    std::vector<Diagnostic> warnings;
    journal_ = std::make_unique<teaching::Journal>(config_.output_dir / "journal.jsonl", &warnings);
    for (const auto& w : warnings) spdlog::warn("{}", w.to_string());
    if (!journal_->grasps().empty()) {
        note(SessionEvent::resumed,
             std::to_string(journal_->grasps().size()) + " taught grasps from " + journal_->file().string());
    }
    write_export();
}

const std::vector<teaching::TaughtGrasp>& TeachingSession::grasps() const { return journal_->grasps(); }

void TeachingSession::localisers_ready() {
    if (phase_ != SessionPhase::waiting_for_localisers) return;
    phase_ = SessionPhase::teaching;
    note(SessionEvent::ready, "both localisers are ready");
    if (tool_connected_) tool_.send(handler_protocol::type::get_state, {});
}

SessionPhase TeachingSession::stop_teaching() {
    if (phase_ == SessionPhase::teaching) {
        phase_ = SessionPhase::stopped;
        start_sent_ = false;
        tool_.send(handler_protocol::type::reset, {});
    }
    return phase_;
}

SessionPhase TeachingSession::resume_teaching() {
    if (phase_ == SessionPhase::stopped) {
        phase_ = SessionPhase::teaching;
        tool_.send(handler_protocol::type::get_state, {});
    }
    return phase_;
}

void TeachingSession::end() { phase_ = SessionPhase::stopping; }

void TeachingSession::on_tool_event(const tool_link::ToolEvent& e) {
    using Kind = tool_link::ToolEvent::Kind;
    switch (e.kind) {
    case Kind::connected:
        tool_connected_ = true;
        tool_state_.reset();  // a new connection: nothing is known until the tool reports
        start_sent_ = false;
        firmware_ = e.firmware;
        note(SessionEvent::tool_connected,
             "handler tool firmware " + e.firmware.version() + " on " + config_.tool.device);
        if (config_.tool.hold_ms > 0) {
            handler_protocol::Configuration wanted;  // zeros keep the tool's other values
            wanted.hold_ms = static_cast<uint16_t>(config_.tool.hold_ms);
            std::vector<uint8_t> payload(handler_protocol::configuration_size);
            handler_protocol::encode_configuration(wanted, payload.data());
            tool_.send(handler_protocol::type::configure, payload);
        }
        tool_.send(handler_protocol::type::get_state, {});
        break;
    case Kind::state_report: {
        const bool first_on_this_connection = !tool_state_.has_value();
        tool_state_ = e.state;
        // A tool that has moved on (it reports every change) heard its answer: a later wait is for a new request,
        // which the last answer must not settle.
        if (e.state != handler_protocol::state::saving && e.state != handler_protocol::state::cancelling) {
            last_answer_.reset();
        }
        note(SessionEvent::tool_state, tool_link::state_name(e.state), {{"state", tool_link::state_name(e.state)}});
        if (first_on_this_connection) resolve_pending_answer(e.state);
        const bool waiting = e.state == handler_protocol::state::waiting_server;
        if (waiting && phase_ == SessionPhase::teaching && !start_sent_) {
            tool_.send(handler_protocol::type::start, {static_cast<uint8_t>(config_.tool.gripper_type)});
            start_sent_ = true;  // a second report of the same wait (two get_states in flight) needs no second start
        }
        if (!waiting) start_sent_ = false;
        break;
    }
    case Kind::save_request:
        begin_save();
        break;
    case Kind::cancel_request:
        cancel_last();
        break;
    case Kind::refused:
        note(SessionEvent::tool_refused,
             "the tool refused message " + std::to_string(e.refused_type) + ": " + tool_link::refusal_name(e.refusal));
        break;
    case Kind::link_lost:
        tool_connected_ = false;
        note(SessionEvent::tool_lost, "tool link lost: " + e.detail + "; teaching resumes when it is back");
        break;
    }
}

void TeachingSession::answer(uint8_t type, uint8_t result, uint8_t reason) {
    last_answer_ = Answer{type, result, reason};
    tool_.answer(type, {result, reason});
    // After the answer, not before: dying in between leaves the change unanswered, and the tool, still waiting
    // after the restart, hears the answer that matches the journal.
    if (result == handler_protocol::result::success) mark_answered();
}

void TeachingSession::mark_answered() {
    try {
        journal_->mark_answered();
    } catch (const std::exception& e) {
        note(SessionEvent::journal_problem, std::string("could not record an answer in the journal: ") + e.what());
    }
}

void TeachingSession::refuse(uint8_t type, uint8_t reason) { answer(type, handler_protocol::result::error, reason); }

// A tool that (re)connects still Saving or Cancelling waits for an answer the old link lost (a pulled cable, a
// restarted graspd): both buttons are dead until it comes. It gets the answer this session gave, when it gave one
// for that request, or the success of a change an earlier graspd journaled and died before answering, so that it
// matches what is durable; otherwise a refusal, and the operator saves again.
void TeachingSession::resolve_pending_answer(uint8_t state) {
    const bool waits_for_save = state == handler_protocol::state::saving;
    const bool waits_for_cancel = state == handler_protocol::state::cancelling;
    if (saving_ || answer_waits_for_export_) return;  // the answer comes when the export is written
    if (!waits_for_save && !waits_for_cancel) {
        mark_answered();  // nobody waits for an unanswered change any more: a later wait is for something else
        return;
    }
    const uint8_t type = waits_for_save ? handler_protocol::type::save_result : handler_protocol::type::cancel_result;
    const std::string request = waits_for_save ? "save" : "cancel";
    if (last_answer_ && last_answer_->type == type) {
        answer(type, last_answer_->result, last_answer_->reason);
        note(SessionEvent::answer_resent, "the tool reconnected waiting for its " + request + "'s answer: sent again");
        return;
    }
    const auto& unanswered = journal_->unanswered();
    const auto change = waits_for_save ? teaching::Unanswered::Change::added : teaching::Unanswered::Change::removed;
    if (!last_answer_ && unanswered && unanswered->change == change) {  // journaled by an earlier graspd
        note(SessionEvent::answer_recovered, "the tool reconnected waiting for the answer to a " + request +
                                                 " of grasp " + std::to_string(unanswered->sequence) +
                                                 " the journal holds: success");
        answer(type, handler_protocol::result::success, handler_protocol::reason::none);
        return;
    }
    refuse(type, handler_protocol::reason::internal);
    mark_answered();
    note(SessionEvent::answer_lost,
         "the tool reconnected waiting for the answer to a " + request + " this session never saw: refused");
}

void TeachingSession::begin_save() {
    if (phase_ != SessionPhase::teaching || saving_) {
        refuse(handler_protocol::type::save_result, handler_protocol::reason::internal);
        note(SessionEvent::save_refused, phase_ != SessionPhase::teaching
                                             ? "not teaching (" + std::string(to_string(phase_)) + ")"
                                             : "a save is in progress");
        return;
    }
    saving_ = true;
    mark_answered();  // a tool asking anew waits for no earlier answer
    const auto requested = Clock::now();
    note(SessionEvent::save_requested, "acquiring the tool and object poses");
    asio::post(workers_, [this, requested] {
        const Localiser::Outcome tool_pose = tool_pose_.acquire();
        Localiser::Outcome object_pose;
        if (tool_pose.status == GRASP_OK) object_pose = object_pose_.acquire();
        asio::post(io_, [this, requested, tool_pose, object_pose] { finish_save(requested, tool_pose, object_pose); });
    });
}

void TeachingSession::finish_save(Clock::time_point requested, const Localiser::Outcome& tool_pose,
                                  const Localiser::Outcome& object_pose) {
    saving_ = false;
    if (tool_pose.status != GRASP_OK) {
        const uint8_t reason = tool_pose.status == GRASP_ERROR_MOVING ? handler_protocol::reason::tool_moving
                                                                      : handler_protocol::reason::tracker_silent;
        refuse(handler_protocol::type::save_result, reason);
        note(SessionEvent::save_refused, "tool pose: " + tool_pose.message,
             {{"reason", tool_link::reason_name(reason)}});
        return;
    }
    if (object_pose.status != GRASP_OK) {
        refuse(handler_protocol::type::save_result, handler_protocol::reason::object_not_found);
        note(SessionEvent::save_refused, "object pose: " + object_pose.message, {{"reason", "object not found"}});
        return;
    }
    teaching::TaughtGrasp g;
    g.tool_in_world = geometry::from_abi(tool_pose.result.pose);
    g.object_in_world = geometry::from_abi(object_pose.result.pose);
    g.tool_quality = tool_pose.result.quality;
    g.object_quality = object_pose.result.quality;
    g.candidate.method_type = config_.tool.method_type;
    g.candidate.gripper_type = config_.tool.gripper_type;
    g.candidate.gripper_parameters = config_.tool.gripper_parameters;
    g.candidate.dofs = config_.tool.dofs;
    g.candidate.pose = teaching::grasp_in_object(g.tool_in_world, g.object_in_world);
    try {
        const teaching::TaughtGrasp& stored = journal_->add(std::move(g));
        const std::string name = "grasp " + std::to_string(stored.sequence);
        saving_ = true;  // until the export holds it and the tool is told
        export_after(name, [this, requested, name, taught = teaching::to_json(stored)] {
            saving_ = false;
            answer(handler_protocol::type::save_result, handler_protocol::result::success,
                   handler_protocol::reason::none);
            // The acquisition windows are the operator holding still, not the daemon's latency.
            const double windows =
                config_.tool_localiser.acquisition_window_s + config_.object_localiser.acquisition_window_s;
            save_ack_ms_.push_back((std::chrono::duration<double>(Clock::now() - requested).count() - windows) *
                                   1000.0);
            note(SessionEvent::grasp_taught, name + " stored", taught);
        });
    } catch (const std::exception& e) {  // the journal refused it, so it is not stored
        refuse(handler_protocol::type::save_result, handler_protocol::reason::storage_failed);
        note(SessionEvent::save_refused, std::string("storage failed: ") + e.what(), {{"reason", "storage failed"}});
    }
}

// The journal is what is durable, and the tool's answer follows it: once a change is journaled the export is only a
// copy, so a failed export is reported (event, /status) and retried with the next change or POST /export, never
// turned into a refusal the journal would contradict after a restart.
void TeachingSession::export_after(const std::string& change, std::function<void()> exported) {
    const bool idle = !running_export_;
    std::optional<ExportBatch>& batch = idle ? running_export_ : next_export_;
    if (!batch) batch.emplace();
    batch->change = change;
    if (exported) batch->exported.push_back(std::move(exported));
    if (idle) start_export();
}

void TeachingSession::start_export() {
    // A snapshot taken on the loop: the journal changes only here, and the worker writes what it was given.
    auto snapshot = std::make_shared<const dataset::Dataset>(journal_->dataset());
    // The worker touches nothing of the session's: a session that goes while an export runs is not finished by it.
    asio::post(exporter_,
               [this, snapshot, file = config_.dataset_file, alive = std::weak_ptr<void>(lifetime_), &io = io_] {
                   std::string error;
                   try {
                       dataset::write_dataset(file, *snapshot);
                   } catch (const std::exception& e) {
                       error = e.what();
                       if (error.empty()) error = "unknown error";
                   }
                   asio::post(io, [this, error, alive] {
                       if (!alive.expired()) finish_export(error);
                   });
               });
}

void TeachingSession::finish_export(const std::string& error) {
    ExportBatch done = std::move(*running_export_);
    running_export_.reset();
    if (!error.empty()) {
        export_problem_ = "the export after " + done.change + " failed (the journal has it): " + error;
        note(SessionEvent::export_failed, export_problem_);
    } else if (!export_problem_.empty()) {
        export_problem_.clear();
        note(SessionEvent::export_recovered, "the export is up to date again");
    }
    if (next_export_) {
        running_export_ = std::move(next_export_);
        next_export_.reset();
        start_export();
    }
    for (const auto& then : done.exported) then();
}

void TeachingSession::export_now(std::function<void(const std::string& problem)> done) {
    export_after("POST /export", [this, done = std::move(done)] { done(export_problem_); });
}

void TeachingSession::flush_export() {
    if (!running_export_ && !next_export_) return;
    try {
        write_export();
    } catch (const std::exception& e) {
        spdlog::error("graspd: the last export failed (the journal has every grasp): {}", e.what());
    }
}

const teaching::TaughtGrasp& TeachingSession::add_manual_grasp(const geometry::Pose& in_object,
                                                               std::vector<double> dofs) {
    teaching::TaughtGrasp g;
    g.candidate.method_type = sdk::registry::method::manual;
    g.candidate.gripper_type = config_.tool.gripper_type;
    g.candidate.gripper_parameters = config_.tool.gripper_parameters;
    g.candidate.dofs = std::move(dofs);
    g.candidate.pose = in_object;
    const dataset::GripperType* type = config_.gui.registry.gripper(g.candidate.gripper_type);
    const std::size_t most = type && !type->dof_joints.empty() ? type->dof_joints.size() : max_dofs;
    if (g.candidate.dofs.size() > most) {
        throw std::invalid_argument("gripper type " + std::to_string(g.candidate.gripper_type) + " has at most " +
                                    std::to_string(most) + " DOF(s), got " + std::to_string(g.candidate.dofs.size()));
    }
    g.tool_in_world = in_object;  // placed in the object's frame: no localiser took part
    const teaching::TaughtGrasp& stored = journal_->add(std::move(g));
    mark_answered();  // the API's caller is answered now; no tool waits for this one
    export_after("grasp " + std::to_string(stored.sequence));
    note(SessionEvent::grasp_taught, "grasp " + std::to_string(stored.sequence) + " placed by hand",
         teaching::to_json(stored));
    return stored;
}

void TeachingSession::test_tool_outputs(uint8_t led, uint8_t relays) {
    if (!tool_connected_) throw ToolNotReady("no handler tool is connected");
    if (tool_state_ != handler_protocol::state::running) {
        throw ToolNotReady(
            "the tool tests its outputs only in Running (LED white), so that no held part drops; it is " +
            std::string(tool_state_ ? tool_link::state_name(*tool_state_) : "in an unknown state"));
    }
    tool_.answer(handler_protocol::type::test_outputs, {led, relays});
    note(SessionEvent::tool_test,
         "output test: LED colour " + std::to_string(led) + ", relays " + std::to_string(relays));
}

void TeachingSession::configure_tool(const handler_protocol::Configuration& timings) {
    if (!tool_connected_) throw ToolNotReady("no handler tool is connected");
    std::vector<uint8_t> payload(handler_protocol::configuration_size);
    handler_protocol::encode_configuration(timings, payload.data());
    tool_.answer(handler_protocol::type::configure, payload);
    note(SessionEvent::tool_configured, "timings sent to the tool (until it is powered off; 0 keeps a value)");
}

const char* to_string(GraspRemover remover) {
    switch (remover) {
    case GraspRemover::tool_cancel:
        return "the tool's cancel";
    case GraspRemover::gui_undo:
        return "the GUI's undo";
    }
    return "?";
}

GraspRemoval TeachingSession::remove_last_grasp(GraspRemover by, std::function<void()> exported) {
    const auto& all = journal_->grasps();
    if (all.empty()) return {std::nullopt, "there is no grasp to remove"};
    const bool by_hand = all.back().candidate.method_type == sdk::registry::method::manual;
    if (by == GraspRemover::gui_undo && !by_hand) {
        return {std::nullopt, "the last grasp (" + std::to_string(all.back().sequence) +
                                  ") was taught with the handler tool: the operator cancels it on the tool"};
    }
    if (by == GraspRemover::tool_cancel && by_hand) {
        return {std::nullopt, "the last grasp (" + std::to_string(all.back().sequence) +
                                  ") was placed by hand in the GUI, after the tool's last save"};
    }
    auto removed = journal_->remove_last();
    if (by != GraspRemover::tool_cancel) mark_answered();  // the API's caller is answered now; no tool waits for it
    export_after("removing grasp " + std::to_string(removed->sequence), std::move(exported));
    note(SessionEvent::grasp_removed, "grasp " + std::to_string(removed->sequence) + " removed by " + to_string(by));
    return {std::move(removed), ""};
}

void TeachingSession::cancel_last() {
    try {
        const GraspRemoval removal = remove_last_grasp(GraspRemover::tool_cancel, [this] {
            answer_waits_for_export_ = false;
            answer(handler_protocol::type::cancel_result, handler_protocol::result::success,
                   handler_protocol::reason::none);
        });
        if (!removal.removed) {
            refuse(handler_protocol::type::cancel_result, handler_protocol::reason::nothing_to_cancel);
            note(SessionEvent::cancel_refused, "nothing of the tool's to cancel: " + removal.refusal);
            return;
        }
        answer_waits_for_export_ = true;
    } catch (const std::exception& e) {
        refuse(handler_protocol::type::cancel_result, handler_protocol::reason::storage_failed);
        note(SessionEvent::cancel_refused, std::string("storage failed: ") + e.what());
    }
}

void TeachingSession::write_export() { dataset::write_dataset(config_.dataset_file, journal_->dataset()); }

json TeachingSession::status() const {
    json latency = json::object();
    if (!save_ack_ms_.empty()) {
        double sum = 0, worst = 0;
        for (double v : save_ack_ms_) {
            sum += v;
            worst = std::max(worst, v);
        }
        latency = {{"count", save_ack_ms_.size()},
                   {"last_ms", save_ack_ms_.back()},
                   {"mean_ms", sum / static_cast<double>(save_ack_ms_.size())},
                   {"max_ms", worst}};
    }
    const std::string state = !tool_connected_ ? "disconnected"
                              : tool_state_    ? tool_link::state_name(*tool_state_)
                                               : "unknown";
    return {{"phase", std::string(to_string(phase_))},
            {"tool",
             {{"device", config_.tool.device},
              {"connected", tool_connected_},
              {"state", state},
              {"firmware", tool_connected_ ? firmware_.version() : ""},
              {"capabilities", tool_connected_ ? capability_names(firmware_.capabilities) : json::array()},
              {"gripper_type", config_.tool.gripper_type},
              {"gripper_parameters", config_.tool.gripper_parameters}}},
            {"grasps", journal_ ? journal_->grasps().size() : 0},
            {"dataset_file", config_.dataset_file.string()},
            {"journal_file", journal_ ? journal_->file().string() : ""},
            {"export_problem", export_problem_},
            {"save_to_ack_latency", latency}};
}

}  // namespace grasp::daemon
