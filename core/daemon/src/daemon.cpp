#include <grasp/daemon/daemon.hpp>

#include <grasp/daemon/event_hub.hpp>
#include <grasp/daemon/http_api.hpp>
#include <grasp/daemon/select_request.hpp>
#include <grasp/daemon/session_phase.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/geometry/pose.hpp>
#include <grasp/plugins/instance.hpp>
#include <grasp/selection/selector.hpp>
#include <grasp/teaching/journal.hpp>
#include <grasp/tool_link/serial_tool.hpp>
#include <grasp/util/child_process.hpp>
#include <grasp/util/process.hpp>

#include <boost/asio.hpp>
#include <spdlog/spdlog.h>

#include <array>
#include <deque>
#include <unistd.h>

namespace grasp::daemon {

namespace asio = boost::asio;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// One localisation method: its executor (the outer system it needs), its plugin, its terminator.
class Localiser {
public:
    explicit Localiser(LocaliserConfig config) : config_(std::move(config)) {}

    void start() {
        if (!config_.executor_cmd.empty()) {
            spdlog::info("{} localiser: starting '{}'", config_.role, config_.executor_cmd);
            executor_ = std::make_unique<ChildProcess>(
                std::vector<std::string>{config_.executor_cmd},
                ChildProcess::Options{.capture_output = false, .output_to_stderr = true, .through_shell = true});
        }
        plugins::HostOptions options;
        options.config_dir = config_.config_dir;
        instance_ = std::make_unique<plugins::PluginInstance>(plugins::PluginLibrary::open(config_.plugin.path),
                                                              config_.plugin.id, config_.plugin_config, options);
        api_ = &instance_->interface<grasp_localisation_interface>(GRASP_LOCALISATION_INTERFACE_ID);
    }

    // Empty when ready, else why not (the executor's end is a reason too).
    std::optional<std::string> not_ready() {
        if (executor_ && !executor_->running()) {
            return "its executor '" + config_.executor_cmd + "' ended (status " +
                   std::to_string(executor_->exit_status().value_or(-1)) + ")";
        }
        std::array<char, 512> text{};
        grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
        if (api_->check_ready(instance_->raw(), &message) == GRASP_OK) return std::nullopt;
        return std::string(text.data());
    }

    struct Outcome {
        grasp_status status = GRASP_OK;
        std::string message;
        grasp_pose_result result{};
    };
    Outcome acquire() {
        Outcome o;
        std::array<char, 512> text{};
        grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
        const grasp_pose_request request{sizeof(grasp_pose_request), 0,
                                         config_.acquisition_window_s + config_.timeout_s,
                                         config_.acquisition_window_s};
        o.status = api_->get_pose(instance_->raw(), &request, &o.result, &message);
        o.message = text.data();
        return o;
    }

    // The terminator, then the executor's whole process group.
    void stop() {
        instance_.reset();
        if (!config_.terminator_cmd.empty()) {
            spdlog::info("{} localiser: running '{}'", config_.role, config_.terminator_cmd);
            const ProcessResult r =
                run_process({"/bin/sh", "-c", config_.terminator_cmd}, {std::chrono::seconds(10), {}});
            if (!r.succeeded()) spdlog::warn("{} localiser: the terminator {}", config_.role, r.describe_end());
        }
        executor_.reset();
    }

    const LocaliserConfig& config() const { return config_; }

private:
    LocaliserConfig config_;
    std::unique_ptr<ChildProcess> executor_;
    std::unique_ptr<plugins::PluginInstance> instance_;
    const grasp_localisation_interface* api_ = nullptr;
};

}  // namespace

struct Daemon::Impl final : ApiHandler {
    DaemonConfig config;
    plugins::Catalog catalog;
    asio::io_context io;
    asio::thread_pool workers{2};
    asio::signal_set signals{io, SIGINT, SIGTERM};
    asio::steady_timer link_timer{io}, reopen_timer{io};
    std::unique_ptr<asio::posix::stream_descriptor> tool_readable;
    std::unique_ptr<tool_link::SerialTool> tool;
    Localiser tool_localiser, object_localiser;
    std::unique_ptr<teaching::Journal> journal;
    std::unique_ptr<HttpApi> api;
    std::map<std::string, std::unique_ptr<selection::Selector>> selectors;
    std::map<std::string, std::shared_ptr<const selection::PreparedDataset>> datasets;

    SessionPhase phase = SessionPhase::waiting_for_localisers;
    std::string problem;  // the last thing that went wrong, for /status
    int exit_code = 0;
    bool tool_connected = false, saving = false;
    std::optional<uint8_t> tool_state;  // as the tool last reported it on this connection
    tool_link::FirmwareInfo firmware;
    std::vector<double> save_ack_ms;
    EventHub events;
    std::shared_ptr<spdlog::logger> previous_logger = spdlog::default_logger();

    Impl(DaemonConfig c, plugins::Catalog cat) :
        config(std::move(c)),
        catalog(std::move(cat)),
        tool_localiser(config.tool_localiser),
        object_localiser(config.object_localiser) {
        // Every log line also goes to the event stream, for the GUI; the previous logger comes back at the end.
        auto sinks = previous_logger->sinks();
        sinks.push_back(make_event_log_sink(io, events));
        auto logger = std::make_shared<spdlog::logger>("graspd", sinks.begin(), sinks.end());
        logger->set_level(previous_logger->level());
        spdlog::set_default_logger(logger);
    }

    ~Impl() override { spdlog::set_default_logger(previous_logger); }

    void note(const std::string& kind, const std::string& text, json data = json::object()) {
        spdlog::info("{}: {}", kind, text);
        data["event"] = kind;
        data["message"] = text;
        events.publish(std::move(data));
    }

    // Start-up -----------------------------------------------------------------------------------------------------

    void start() {
        std::vector<Diagnostic> warnings;
        journal = std::make_unique<teaching::Journal>(config.output_dir / "journal.jsonl", &warnings);
        for (const auto& w : warnings) spdlog::warn("{}", w.to_string());
        if (!journal->grasps().empty()) {
            note("resumed",
                 std::to_string(journal->grasps().size()) + " taught grasps from " + journal->file().string());
        }
        export_dataset();
        for (const auto& [name, file] : config.cascades) {
            selectors[name] = std::make_unique<selection::Selector>(selection::load_cascade(file, catalog));
        }
        for (const auto& [name, file] : config.datasets) datasets[name] = selection::PreparedDataset::load(file);
        api = std::make_unique<HttpApi>(io, config.listen_address, config.port, config.token, *this, events);
        std::printf("LISTENING %u\n", api->port());
        std::fflush(stdout);
        spdlog::info("graspd: API on http://{}:{}", config.listen_address, api->port());
        signals.async_wait([this](boost::system::error_code error, int signal) {
            if (!error) shutdown("signal " + std::to_string(signal), 0);
        });
        tool_localiser.start();
        object_localiser.start();
        asio::post(workers, [this] { wait_for_localisers(); });
        open_tool();
        service_tool();
    }

    void wait_for_localisers() {
        const auto start = Clock::now();
        for (Localiser* l : {&tool_localiser, &object_localiser}) {
            std::optional<std::string> reason;
            while ((reason = l->not_ready())) {
                if (seconds_since(start) > l->config().ready_timeout_s) {
                    const std::string why = l->config().role + " localiser (" + l->config().plugin.name +
                                            ") not ready after " + std::to_string(l->config().ready_timeout_s) +
                                            " s: " + *reason;
                    asio::post(io, [this, why] { shutdown(why, 1); });
                    return;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
            }
        }
        asio::post(io, [this] {
            if (phase != SessionPhase::waiting_for_localisers) return;
            phase = SessionPhase::teaching;
            note("ready", "both localisers are ready");
            if (tool_connected) tool->link().send(handler_protocol::type::get_state, {});
        });
    }

    // The tool link ------------------------------------------------------------------------------------------------

    void open_tool() {
        tool = std::make_unique<tool_link::SerialTool>(config.tool.device);
        try {
            tool->open();
        } catch (const tool_link::ToolLinkError& e) {
            problem = e.what();
            spdlog::warn("{}; retrying every second", e.what());
            tool.reset();
            reopen_timer.expires_after(std::chrono::seconds(1));
            reopen_timer.async_wait([this](boost::system::error_code error) {
                if (!error && phase != SessionPhase::stopping) open_tool();
            });
            return;
        }
        tool_readable = std::make_unique<asio::posix::stream_descriptor>(io, ::dup(tool->native_handle()));
        wait_readable();
    }

    void wait_readable() {
        if (!tool_readable) return;
        tool_readable->async_wait(asio::posix::stream_descriptor::wait_read, [this](boost::system::error_code error) {
            if (error) return;
            service_once();
            wait_readable();
        });
    }

    // The link's own timers (retries 100 ms, heartbeat 250 ms) need a pass every so often even when nothing arrives.
    void service_tool() {
        service_once();
        link_timer.expires_after(std::chrono::milliseconds(20));
        link_timer.async_wait([this](boost::system::error_code error) {
            if (!error) service_tool();
        });
    }

    void service_once() {
        if (!tool) return;
        tool->service();
        for (const tool_link::ToolEvent& e : tool->take_events()) on_tool_event(e);
        if (tool && !tool->is_open()) close_tool();
    }

    void close_tool() {
        tool_readable.reset();
        tool.reset();
        tool_connected = false;
        if (phase == SessionPhase::stopping) return;
        reopen_timer.expires_after(std::chrono::seconds(1));
        reopen_timer.async_wait([this](boost::system::error_code error) {
            if (!error && phase != SessionPhase::stopping) open_tool();
        });
    }

    void on_tool_event(const tool_link::ToolEvent& e) {
        using Kind = tool_link::ToolEvent::Kind;
        switch (e.kind) {
        case Kind::connected:
            tool_connected = true;
            tool_state.reset();  // a new connection: nothing is known until the tool reports
            firmware = e.firmware;
            note("tool_connected", "handler tool firmware " + e.firmware.version() + " on " + config.tool.device);
            if (config.tool.hold_ms > 0) {
                handler_protocol::Configuration wanted;  // zeros keep the tool's other values
                wanted.hold_ms = static_cast<uint16_t>(config.tool.hold_ms);
                std::vector<uint8_t> payload(handler_protocol::configuration_size);
                handler_protocol::encode_configuration(wanted, payload.data());
                tool->link().send(handler_protocol::type::configure, payload);
            }
            tool->link().send(handler_protocol::type::get_state, {});
            break;
        case Kind::state_report:
            tool_state = e.state;
            note("tool_state", tool_link::state_name(e.state), {{"state", tool_link::state_name(e.state)}});
            if (e.state == handler_protocol::state::waiting_server && phase == SessionPhase::teaching) {
                tool->link().send(handler_protocol::type::start, {static_cast<uint8_t>(config.tool.gripper_type)});
            }
            break;
        case Kind::save_request:
            begin_save();
            break;
        case Kind::cancel_request:
            cancel_last();
            break;
        case Kind::refused:
            note("tool_refused", "the tool refused message " + std::to_string(e.refused_type) + ": " +
                                     tool_link::refusal_name(e.refusal));
            break;
        case Kind::link_lost:
            tool_connected = false;
            problem = "tool link lost: " + e.detail;
            note("tool_lost", problem + "; teaching resumes when it is back");
            break;
        }
    }

    // Teaching -----------------------------------------------------------------------------------------------------

    void answer(uint8_t type, uint8_t result, uint8_t reason) {
        if (tool) tool->link().send(type, {result, reason});
        service_once();  // write it now rather than at the next tick
    }

    void begin_save() {
        if (phase != SessionPhase::teaching || saving) {
            answer(handler_protocol::type::save_result, handler_protocol::result::error,
                   handler_protocol::reason::internal);
            note("save_refused", phase != SessionPhase::teaching
                                     ? "not teaching (" + std::string(to_string(phase)) + ")"
                                     : "a save is in progress");
            return;
        }
        saving = true;
        const auto requested = Clock::now();
        note("save_requested", "acquiring the tool and object poses");
        asio::post(workers, [this, requested] {
            auto tool_pose = tool_localiser.acquire();
            Localiser::Outcome object_pose;
            if (tool_pose.status == GRASP_OK) object_pose = object_localiser.acquire();
            asio::post(io,
                       [this, requested, tool_pose, object_pose] { finish_save(requested, tool_pose, object_pose); });
        });
    }

    void finish_save(Clock::time_point requested, const Localiser::Outcome& tool_pose,
                     const Localiser::Outcome& object_pose) {
        saving = false;
        if (tool_pose.status != GRASP_OK) {
            const uint8_t reason = tool_pose.status == GRASP_ERROR_MOVING ? handler_protocol::reason::tool_moving
                                                                          : handler_protocol::reason::tracker_silent;
            answer(handler_protocol::type::save_result, handler_protocol::result::error, reason);
            note("save_refused", "tool pose: " + tool_pose.message, {{"reason", tool_link::reason_name(reason)}});
            return;
        }
        if (object_pose.status != GRASP_OK) {
            answer(handler_protocol::type::save_result, handler_protocol::result::error,
                   handler_protocol::reason::object_not_found);
            note("save_refused", "object pose: " + object_pose.message, {{"reason", "object not found"}});
            return;
        }
        teaching::TaughtGrasp g;
        g.tool_in_world = geometry::from_abi(tool_pose.result.pose);
        g.object_in_world = geometry::from_abi(object_pose.result.pose);
        g.tool_quality = tool_pose.result.quality;
        g.object_quality = object_pose.result.quality;
        g.candidate.method_type = config.tool.method_type;
        g.candidate.gripper_type = config.tool.gripper_type;
        g.candidate.gripper_parameters = config.tool.gripper_parameters;
        g.candidate.dofs = config.tool.dofs;
        g.candidate.pose = teaching::grasp_in_object(g.tool_in_world, g.object_in_world);
        try {
            const teaching::TaughtGrasp& stored = journal->add(std::move(g));
            export_dataset();
            answer(handler_protocol::type::save_result, handler_protocol::result::success,
                   handler_protocol::reason::none);
            const double windows =
                config.tool_localiser.acquisition_window_s + config.object_localiser.acquisition_window_s;
            const double ms = (seconds_since(requested) - windows) * 1000.0;
            save_ack_ms.push_back(ms);
            note("grasp_taught", "grasp " + std::to_string(stored.sequence) + " stored", teaching::to_json(stored));
        } catch (const std::exception& e) {
            answer(handler_protocol::type::save_result, handler_protocol::result::error,
                   handler_protocol::reason::storage_failed);
            note("save_refused", std::string("storage failed: ") + e.what(), {{"reason", "storage failed"}});
        }
    }

    // The journal first, then the export: the removal is durable before anyone is told. Throws when storage fails.
    std::optional<teaching::TaughtGrasp> remove_last_grasp(const std::string& by) {
        auto removed = journal->remove_last();
        if (!removed) return removed;
        export_dataset();
        note("grasp_removed", "grasp " + std::to_string(removed->sequence) + " removed " + by);
        return removed;
    }

    void cancel_last() {
        try {
            if (!remove_last_grasp("by the tool's cancel")) {
                answer(handler_protocol::type::cancel_result, handler_protocol::result::error,
                       handler_protocol::reason::nothing_to_cancel);
                note("cancel_refused", "nothing to cancel");
                return;
            }
            answer(handler_protocol::type::cancel_result, handler_protocol::result::success,
                   handler_protocol::reason::none);
        } catch (const std::exception& e) {
            answer(handler_protocol::type::cancel_result, handler_protocol::result::error,
                   handler_protocol::reason::storage_failed);
            note("cancel_refused", std::string("storage failed: ") + e.what());
        }
    }

    void export_dataset() { dataset::write_dataset(config.dataset_file, journal->dataset()); }

    // Ending -------------------------------------------------------------------------------------------------------

    void shutdown(const std::string& why, int code) {
        if (phase == SessionPhase::stopping) return;
        if (code != 0) {
            problem = why;
            spdlog::error("graspd: {}", why);
        } else {
            spdlog::info("graspd: stopping ({})", why);
        }
        phase = SessionPhase::stopping;
        exit_code = code;
        signals.cancel();
        link_timer.cancel();
        reopen_timer.cancel();
        tool_readable.reset();
        tool.reset();
        if (api) api->close();
        io.stop();
    }

    // The API ------------------------------------------------------------------------------------------------------

    json status() const {
        json latency = json::object();
        if (!save_ack_ms.empty()) {
            double sum = 0, worst = 0;
            for (double v : save_ack_ms) {
                sum += v;
                worst = std::max(worst, v);
            }
            latency = {{"count", save_ack_ms.size()},
                       {"last_ms", save_ack_ms.back()},
                       {"mean_ms", sum / save_ack_ms.size()},
                       {"max_ms", worst}};
        }
        return {{"phase", std::string(to_string(phase))},
                {"problem", problem},
                {"tool",
                 {{"device", config.tool.device},
                  {"connected", tool_connected},
                  {"state", !tool_connected ? "disconnected"
                            : tool_state    ? tool_link::state_name(*tool_state)
                                            : "unknown"},
                  {"firmware", tool_connected ? firmware.version() : ""}}},
                {"grasps", journal ? journal->grasps().size() : 0},
                {"dataset_file", config.dataset_file.string()},
                {"journal_file", journal ? journal->file().string() : ""},
                {"save_to_ack_latency", latency},
                {"cascades",
                 [&] {
                     json names = json::array();
                     for (const auto& [name, s] : selectors) names.push_back(name);
                     return names;
                 }()},
                {"datasets", [&] {
                     json names = json::array();
                     for (const auto& [name, d] : datasets) names.push_back(name);
                     return names;
                 }()}};
    }

    void handle(const std::string& method, const std::string& path, const json& body, Responder respond) override {
        auto only = [&](const char* wanted) {
            if (method == wanted) return true;
            respond(api_error(405, path + " takes " + wanted + ", not " + method));
            return false;
        };
        try {
            if (path == "/status") {
                if (only("GET")) respond({200, status()});
            } else if (path == "/events") {
                if (only("GET")) respond({200, {{"events", json(events.backlog())}}});
            } else if (path == "/grasps") {
                if (!only("GET")) return;
                json list = json::array();
                for (const auto& g : journal->grasps()) list.push_back(teaching::to_json(g));
                respond({200, {{"grasps", std::move(list)}}});
            } else if (path == "/grasps/delete-last") {
                if (!only("POST")) return;
                const auto removed = remove_last_grasp("through the API");
                if (!removed) return respond(api_error(409, "there is no taught grasp to delete"));
                respond({200, {{"removed", removed->sequence}, {"grasps", journal->grasps().size()}}});
            } else if (path == "/export") {
                if (!only("POST")) return;
                export_dataset();
                respond({200, {{"file", config.dataset_file.string()}, {"grasps", journal->grasps().size()}}});
            } else if (path == "/session/stop") {
                if (!only("POST")) return;
                if (phase == SessionPhase::teaching) {
                    phase = SessionPhase::stopped;
                    if (tool) tool->link().send(handler_protocol::type::reset, {});
                }
                respond({200, {{"phase", std::string(to_string(phase))}}});
            } else if (path == "/session/start") {
                if (!only("POST")) return;
                if (phase == SessionPhase::stopped) {
                    phase = SessionPhase::teaching;
                    if (tool) tool->link().send(handler_protocol::type::get_state, {});
                }
                respond({200, {{"phase", std::string(to_string(phase))}}});
            } else if (path == "/datasets") {
                if (only("POST")) preload(body, respond);
            } else if (path == "/select") {
                if (only("POST")) select(body, respond);
            } else {
                respond(api_error(404, "no such endpoint: " + path + " (docs/api.md)"));
            }
        } catch (const InputError& e) {
            const auto& d = e.diagnostics();
            respond(api_error(400, d.empty() ? e.what() : d.front().message, d.empty() ? "" : d.front().key));
        }
    }

    static std::string required_string(const json& body, const char* field) {
        if (!body.contains(field) || !body[field].is_string() || body[field].get<std::string>().empty()) {
            throw InputError({{Severity::error, {}, field, "a non-empty string is required"}});
        }
        return body[field].get<std::string>();
    }

    void preload(const json& body, const Responder& respond) {
        const std::string name = required_string(body, "name");
        const std::string file = required_string(body, "file");
        asio::post(workers, [this, name, file, respond] {
            try {
                auto dataset = selection::PreparedDataset::load(file);
                asio::post(io, [this, name, dataset, respond] {
                    datasets[name] = dataset;
                    respond({200, {{"name", name}, {"candidates", dataset->candidates().size()}}});
                });
            } catch (const std::exception& e) {
                asio::post(io,
                           [respond, message = std::string(e.what())] { respond(api_error(400, message, "file")); });
            }
        });
    }

    void select(const json& body, const Responder& respond) {
        std::vector<std::string> cascades;
        for (const auto& [name, selector] : selectors) cascades.push_back(name);
        SelectRequest decoded = decode_select_request(body, cascades);
        const auto selector = selectors.find(decoded.cascade);
        selection::Request request = std::move(decoded.request);
        const std::string dataset_file = decoded.dataset_file;
        if (!decoded.dataset.empty()) {
            const auto found = datasets.find(decoded.dataset);
            if (found == datasets.end()) {
                throw InputError(
                    {{Severity::error, {}, "dataset", "no pre-loaded dataset named '" + decoded.dataset + "'"}});
            }
            request.dataset = found->second;
        }
        selection::Selector* chosen = selector->second.get();
        const auto received = Clock::now();
        asio::post(workers, [this, chosen, request, dataset_file, respond, received]() mutable {
            ApiResponse response;
            try {
                if (!dataset_file.empty()) request.dataset = selection::PreparedDataset::load(dataset_file);
                response.body = selection::to_json(chosen->select(request));
                response.body["server_ms"] = seconds_since(received) * 1000.0;
            } catch (const InputError& e) {
                const auto& d = e.diagnostics();
                response = api_error(400, d.empty() ? e.what() : d.front().to_string(), d.empty() ? "" : d.front().key);
            } catch (const std::exception& e) {
                response = api_error(500, e.what());
            }
            asio::post(io, [respond, response] { respond(response); });
        });
    }
};

Daemon::Daemon(DaemonConfig config, plugins::Catalog catalog) :
    impl_(std::make_unique<Impl>(std::move(config), std::move(catalog))) {}

Daemon::~Daemon() = default;

int Daemon::run() {
    try {
        impl_->start();
    } catch (const std::exception& e) {
        impl_->shutdown(e.what(), 1);
    }
    impl_->io.run();
    impl_->workers.join();  // a pose acquisition in flight ends within its timeout
    impl_->tool_localiser.stop();
    impl_->object_localiser.stop();
    return impl_->exit_code;
}

}  // namespace grasp::daemon
