#include <grasp/daemon/daemon.hpp>

#include <grasp/daemon/data_folders.hpp>
#include <grasp/daemon/hub_session_events.hpp>
#include <grasp/web/event_hub.hpp>
#include <grasp/web/http_api.hpp>
#include <grasp/web/routes.hpp>
#include <grasp/daemon/localisation_editor.hpp>
#include <grasp/daemon/localiser.hpp>
#include <grasp/daemon/request_codec.hpp>
#include <grasp/daemon/teaching_session.hpp>
#include <grasp/web/viewer_endpoints.hpp>
#include <grasp/web/web_assets.hpp>
#include <grasp/geometry/pose_json.hpp>
#include <grasp/selection/selector.hpp>
#include <grasp/teaching/journal.hpp>
#include <grasp/tool_link/serial_tool.hpp>

#include <boost/asio.hpp>
#include <spdlog/spdlog.h>

#include <unistd.h>

namespace grasp::daemon {

using namespace grasp::web;  // the HTTP layer graspd answers through

namespace asio = boost::asio;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

struct Daemon::Impl final : ApiHandler, ToolPort {
    DaemonConfig config;
    plugins::Catalog catalog;
    asio::io_context io;
    // Saves have a thread of their own: a queue of selections on large files must not delay a save's answer or
    // its acquisition window.
    asio::thread_pool teaching_worker{1};
    asio::thread_pool export_worker{1};  // the teaching session's exports, one at a time
    asio::thread_pool workers{2};        // selections and pre-loads, at most max_pending_requests queued or running
    std::size_t pending_requests = 0;    // on the event loop only
    asio::signal_set signals{io, SIGINT, SIGTERM};
    asio::steady_timer link_timer{io}, reopen_timer{io};
    std::unique_ptr<asio::posix::stream_descriptor> tool_readable;
    std::unique_ptr<tool_link::SerialTool> tool;
    Localiser tool_localiser, object_localiser;
    DataFolders data_folders;
    EventHub events;
    HubSessionEvents session_events{events};
    TeachingSession session;
    std::unique_ptr<HttpApi> api;
    WebAssets web = WebAssets::load(web_dir());
    ViewerEndpoints viewer{config.gui};
    LocalisationEditor localisation_editor{config, catalog};
    std::map<std::string, std::unique_ptr<selection::Selector>> selectors;
    NamedDatasets datasets;

    std::string problem;  // the last thing that went wrong, for /status
    int exit_code = 0;
    std::shared_ptr<spdlog::logger> previous_logger = spdlog::default_logger();

    Impl(DaemonConfig c, plugins::Catalog cat) :
        config(std::move(c)),
        catalog(std::move(cat)),
        tool_localiser(config.tool_localiser),
        object_localiser(config.object_localiser),
        data_folders(config.data_dirs),
        session(config, tool_localiser, object_localiser, io, teaching_worker, export_worker, *this, session_events) {
        // Every log line also goes to the event stream, for the GUI; the previous logger comes back at the end.
        auto sinks = previous_logger->sinks();
        sinks.push_back(make_event_log_sink(io, events));
        auto logger = std::make_shared<spdlog::logger>("graspd", sinks.begin(), sinks.end());
        logger->set_level(previous_logger->level());
        spdlog::set_default_logger(logger);
    }

    ~Impl() override { spdlog::set_default_logger(previous_logger); }

    bool stopping() const { return session.phase() == SessionPhase::stopping; }

    // Start-up -----------------------------------------------------------------------------------------------------

    void start() {
        session.open();
        for (const auto& [name, file] : config.cascades) {
            selectors[name] = std::make_unique<selection::Selector>(selection::load_cascade(file, catalog));
        }
        for (const auto& [name, file] : config.datasets) datasets[name] = selection::PreparedDataset::load(file);
        api = std::make_unique<HttpApi>(io, config.listen_address, config.port, config.token, *this, events, &web);
        std::printf("LISTENING %u\n", api->port());
        std::fflush(stdout);
        spdlog::info("graspd: API on http://{}:{}", config.listen_address, api->port());
        if (web.empty()) {
            spdlog::warn("graspd: no web GUI ({})", web.missing_reason());
        } else {
            spdlog::info("graspd: web GUI on http://{}:{}/gui/", config.listen_address, api->port());
        }
        signals.async_wait([this](boost::system::error_code error, int signal) {
            if (!error) shutdown("signal " + std::to_string(signal), 0);
        });
        tool_localiser.start();
        object_localiser.start();
        asio::post(teaching_worker, [this] { wait_for_localisers(); });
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
        asio::post(io, [this] { session.localisers_ready(); });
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
                if (!error && !stopping()) open_tool();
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
        session.tool_closed();
        if (stopping()) return;
        reopen_timer.expires_after(std::chrono::seconds(1));
        reopen_timer.async_wait([this](boost::system::error_code error) {
            if (!error && !stopping()) open_tool();
        });
    }

    void on_tool_event(const tool_link::ToolEvent& e) {
        if (e.kind == tool_link::ToolEvent::Kind::link_lost) problem = "tool link lost: " + e.detail;
        session.on_tool_event(e);
    }

    void send(uint8_t type, const std::vector<uint8_t>& payload) override {
        if (tool) tool->link().send(type, payload);
    }

    void answer(uint8_t type, const std::vector<uint8_t>& payload) override {
        send(type, payload);
        service_once();  // write it now rather than at the next tick
    }

    // Ending -------------------------------------------------------------------------------------------------------

    void shutdown(const std::string& why, int code) {
        if (stopping()) return;
        if (code != 0) {
            problem = why;
            spdlog::error("graspd: {}", why);
        } else {
            spdlog::info("graspd: stopping ({})", why);
        }
        session.end();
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
        json names_of_cascades = json::array(), names_of_datasets = json::array();
        for (const auto& [name, selector] : selectors) names_of_cascades.push_back(name);
        for (const auto& [name, dataset] : datasets) names_of_datasets.push_back(name);
        json body = session.status();
        body["problem"] = problem;
        body["cascades"] = std::move(names_of_cascades);
        body["datasets"] = std::move(names_of_datasets);
        body["event_subscribers"] = events.subscribers();
        return body;
    }

    // One request as a route's handler gets it: `placeholder` is what the pattern's NAME, ROLE or PATH matched.
    struct ApiCall {
        const std::string& method;
        const std::string& path;
        const std::string& placeholder;
        const json& body;
    };
    struct Route {
        web::Endpoint endpoint;  // web/routes.hpp
        void (Impl::*answer)(const ApiCall&, const Responder&);
    };
    // Every endpoint graspd answers, in docs/api.md's order (a test holds the two equal); the event stream is the
    // HTTP layer's own.
    static const std::vector<Route>& routes();

    void handle(const std::string& method, const std::string& path, const json& body, Responder respond) override {
        try {
            const web::RouteMatch match = web::match_endpoint(routes(), method, path);
            if (match.index)
                return (this->*routes()[*match.index].answer)({method, path, match.placeholder, body}, respond);
            if (!match.allowed.empty())
                return respond(api_error(405, path + " takes " + match.allowed + ", not " + method));
            respond(api_error(404, "no such endpoint: " + path + " (docs/api.md)"));
        } catch (const InputError& e) {
            const auto& d = e.diagnostics();
            respond(api_error(400, d.empty() ? e.what() : d.front().message, d.empty() ? "" : d.front().key));
        }
    }

    void answer_status(const ApiCall&, const Responder& respond) { respond({200, status()}); }
    void answer_events(const ApiCall&, const Responder& respond) {
        respond({200, {{"events", json(events.backlog())}}});
    }
    void answer_grasps(const ApiCall&, const Responder& respond) {
        json list = json::array();
        for (const auto& g : session.grasps()) list.push_back(teaching::to_json(g));
        respond({200, {{"grasps", std::move(list)}}});
    }
    void undo_grasp(const ApiCall&, const Responder& respond) {
        const GraspRemoval removal = session.remove_last_grasp(GraspRemover::gui_undo);
        if (!removal.removed) return respond(api_error(409, removal.refusal));
        respond({200, {{"removed", removal.removed->sequence}, {"grasps", session.grasps().size()}}});
    }
    void describe_localisation(const ApiCall&, const Responder& respond) {
        respond({200, localisation_editor.describe()});
    }
    void save_localisation(const ApiCall& call, const Responder& respond) {
        ApiResponse saved = localisation_editor.save(call.placeholder, call.body);
        if (saved.status == 200)
            spdlog::info("localisation: {} saved; it applies when graspd next starts", call.placeholder);
        respond(std::move(saved));
    }
    void export_grasps(const ApiCall&, const Responder& respond) {
        session.export_now([this, respond](const std::string& problem) {
            if (!problem.empty()) {
                return respond(api_error(500, "the export failed (the journal has every grasp): " + problem));
            }
            respond({200, {{"file", config.dataset_file.string()}, {"grasps", session.grasps().size()}}});
        });
    }
    void stop_session(const ApiCall&, const Responder& respond) {
        respond({200, {{"phase", std::string(to_string(session.stop_teaching()))}}});
    }
    void start_session(const ApiCall&, const Responder& respond) {
        respond({200, {{"phase", std::string(to_string(session.resume_teaching()))}}});
    }
    // What the GUI draws: web::ViewerEndpoints, which `grasp view` serves too.
    void answer_viewer(const ApiCall& call, const Responder& respond) {
        std::optional<ApiResponse> answered = viewer.answer(call.method, call.path, datasets);
        respond(answered ? std::move(*answered) : api_error(404, "no such endpoint: " + call.path + " (docs/api.md)"));
    }

    void test_tool(const ApiCall& call, const Responder& respond) {
        const ToolTestRequest request = decode_tool_test_request(call.body);
        try {
            session.test_tool_outputs(request.led, request.relays);
            respond({200, {{"led", request.led}, {"relays", request.relays}}});
        } catch (const ToolNotReady& e) {
            respond(api_error(409, e.what()));
        }
    }

    void configure_tool(const ApiCall& call, const Responder& respond) {
        const handler_protocol::Configuration timings = decode_tool_configuration(call.body);
        try {
            session.configure_tool(timings);
            respond({200, {{"sent", call.body}}});
        } catch (const ToolNotReady& e) {
            respond(api_error(409, e.what()));
        }
    }

    void add_manual_grasp(const ApiCall& call, const Responder& respond) {
        ManualGraspRequest request = decode_manual_grasp_request(call.body);
        try {
            const teaching::TaughtGrasp& stored =
                session.add_manual_grasp(request.pose, request.dofs ? std::move(*request.dofs) : config.tool.dofs);
            respond({200, {{"added", stored.sequence}, {"grasps", session.grasps().size()}}});
        } catch (const std::invalid_argument& e) {
            respond(api_error(400, e.what(), "dofs"));
        } catch (const std::exception& e) {
            respond(api_error(500, std::string("the journal refused the grasp: ") + e.what()));
        }
    }

    // Runs `job` on a worker, or answers 503 at once when max_pending_requests are queued or running already: a
    // burst of requests on large files waits in no unbounded queue.
    template <class Job>
    void on_worker(const Responder& respond, Job job) {
        if (pending_requests >= config.max_pending_requests) {
            return respond(api_error(503, "busy: " + std::to_string(pending_requests) +
                                              " selections and pre-loads are queued or running (selection/"
                                              "max_pending_requests); retry shortly"));
        }
        ++pending_requests;
        asio::post(workers, [this, respond, job = std::move(job)]() mutable {
            ApiResponse response = job();
            asio::post(io, [this, respond, response = std::move(response)] {
                --pending_requests;
                respond(response);
            });
        });
    }

    // Read as a copy: the client's file may be truncated while it is read, and a mapping would fault (SIGBUS).
    static std::shared_ptr<const selection::PreparedDataset> read_clients_dataset(const std::filesystem::path& file) {
        return selection::PreparedDataset::load(file, FileAccess::copy);
    }

    static ApiResponse refusal(const InputError& e, const std::string& field) {
        const auto& d = e.diagnostics();
        return api_error(400, d.empty() ? e.what() : d.front().to_string(),
                         d.empty() || d.front().key.empty() ? field : d.front().key);
    }

    void preload(const ApiCall& call, const Responder& respond) {
        const json& body = call.body;
        const DatasetRequest request = decode_dataset_request(body);
        const std::filesystem::path file = data_folders.resolve(request.file, "file");
        on_worker(respond, [this, name = request.name, file]() -> ApiResponse {
            try {
                auto dataset = read_clients_dataset(file);
                const std::size_t count = dataset->candidates().size();
                asio::post(io, [this, name, dataset] { datasets[name] = dataset; });
                return {200, {{"name", name}, {"candidates", count}}};
            } catch (const InputError& e) {
                return refusal(e, "file");
            } catch (const std::exception& e) {
                return api_error(500, e.what());
            }
        });
    }

    void select(const ApiCall& call, const Responder& respond) {
        const json& body = call.body;
        std::vector<std::string> cascades;
        for (const auto& [name, selector] : selectors) cascades.push_back(name);
        SelectRequest decoded = decode_select_request(body, cascades);
        const auto selector = selectors.find(decoded.cascade);
        selection::Request request = std::move(decoded.request);
        std::filesystem::path dataset_file;
        if (decoded.dataset.empty()) dataset_file = data_folders.resolve(decoded.dataset_file, "dataset_file");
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
        on_worker(respond, [chosen, request, dataset_file, received]() mutable -> ApiResponse {
            try {
                if (!dataset_file.empty()) request.dataset = read_clients_dataset(dataset_file);
                ApiResponse response{200, selection::to_json(chosen->select(request), *request.dataset)};
                response.body["server_ms"] = seconds_since(received) * 1000.0;
                return response;
            } catch (const InputError& e) {
                return refusal(e, dataset_file.empty() ? "" : "dataset_file");
            } catch (const std::exception& e) {
                return api_error(500, e.what());
            }
        });
    }
};

const std::vector<Daemon::Impl::Route>& Daemon::Impl::routes() {
    static const std::vector<Route> table = [] {
        std::vector<Route> routes = {
            {{"GET", "/status"}, &Impl::answer_status},
            {{"GET", "/events"}, &Impl::answer_events},
            {{"POST", "/session/stop"}, &Impl::stop_session},
            {{"POST", "/session/start"}, &Impl::start_session},
            {{"GET", "/grasps"}, &Impl::answer_grasps},
            {{"POST", "/grasps/delete-last"}, &Impl::undo_grasp},
            {{"POST", "/export"}, &Impl::export_grasps},
            {{"POST", "/grasps/manual"}, &Impl::add_manual_grasp},
            {{"POST", "/tool/test"}, &Impl::test_tool},
            {{"POST", "/tool/configure"}, &Impl::configure_tool},
            {{"GET", "/localisation"}, &Impl::describe_localisation},
            {{"PUT", "/localisation/ROLE"}, &Impl::save_localisation},
        };
        for (const web::Endpoint& viewer : web::ViewerEndpoints::endpoints())
            routes.push_back({viewer, &Impl::answer_viewer});
        routes.push_back({{"POST", "/datasets"}, &Impl::preload});
        routes.push_back({{"POST", "/select"}, &Impl::select});
        return routes;
    }();
    return table;
}

std::vector<std::string> Daemon::endpoints() {
    std::vector<std::string> endpoints;
    for (const Impl::Route& route : Impl::routes()) {
        endpoints.push_back(std::string(route.endpoint.method) + " " + route.endpoint.pattern);
    }
    return endpoints;
}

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
    impl_->teaching_worker.join();  // a pose acquisition in flight ends within its timeout
    impl_->export_worker.join();
    impl_->session.flush_export();
    impl_->workers.join();
    impl_->tool_localiser.stop();
    impl_->object_localiser.stop();
    return impl_->exit_code;
}

}  // namespace grasp::daemon
