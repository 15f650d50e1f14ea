// grasp view: the web GUI's dataset viewer on one dataset, without a daemon. It serves the GUI and a read-only API
// (GET /status, /scene, /datasets) on loopback, prints the URL and runs until Ctrl-C (docs/gui.md).
#include "commands.hpp"

#include <grasp/web/event_hub.hpp>
#include <grasp/web/http_api.hpp>
#include <grasp/web/viewer_endpoints.hpp>
#include <grasp/web/web_assets.hpp>
#include <grasp/selection/selector.hpp>

#include <boost/asio.hpp>

#include <iostream>

namespace grasp::cli {

namespace {

struct ViewOptions {
    std::filesystem::path dataset, mesh, gripper, gripper_urdf, evaluation;
    std::vector<double> gripper_urdf_tcp{0, 0, 0, 0, 0, 0, 1};
    double mesh_scale = 1.0;
    unsigned short port = 0;
    std::string address = "127.0.0.1";
};

// Answers what the dataset viewer reads; everything else is a 404 (nothing here changes a file).
class ViewHandler final : public web::ApiHandler {
public:
    ViewHandler(const ViewOptions& options, const web::ViewerScene& scene, web::NamedDatasets datasets) :
        endpoints_(scene, options.evaluation.empty() ? web::EvaluationByCandidate{}
                                                     : web::load_evaluation_report(options.evaluation)),
        datasets_(std::move(datasets)) {}

    void handle(const std::string& method, const std::string& path, const nlohmann::json&,
                web::Responder respond) override {
        static const std::vector<web::Endpoint> routes = [] {
            std::vector<web::Endpoint> table = {{"GET", "/status"}};
            for (const web::Endpoint& viewer : web::ViewerEndpoints::endpoints()) table.push_back(viewer);
            return table;
        }();
        const web::RouteMatch match = web::match_endpoint(routes, method, path);
        if (match.index == std::size_t{0}) {
            nlohmann::json names = nlohmann::json::array();
            for (const auto& [name, dataset] : datasets_) names.push_back(name);
            return respond({200, {{"mode", "view"}, {"datasets", names}}});
        }
        if (match.index) return respond(*endpoints_.answer(method, path, datasets_));
        if (!match.allowed.empty())
            return respond(web::api_error(405, path + " takes " + match.allowed + ", not " + method));
        respond(web::api_error(404, "grasp view answers only GET /status, /scene and /datasets", "path"));
    }

private:
    web::ViewerEndpoints endpoints_;
    web::NamedDatasets datasets_;
};

web::ViewerScene scene_of(const ViewOptions& options, const Globals& globals) {
    web::ViewerScene scene{options.mesh, options.mesh_scale, options.gripper, {}, options.gripper_urdf, {}, {}};
    std::copy(options.gripper_urdf_tcp.begin(), options.gripper_urdf_tcp.end(), scene.gripper_urdf_tcp.begin());
    scene.registry = load_registry(globals);
    return scene;
}

int run_view(const ViewOptions& options, const Globals& globals) {
    const web::WebAssets web = web::WebAssets::load(web::web_dir());
    if (web.empty()) {
        std::cerr << "grasp view: " << web.missing_reason() << "\n";
        return 1;
    }
    web::NamedDatasets datasets{
        {options.dataset.stem().string(), selection::PreparedDataset::load(options.dataset, FileAccess::copy)}};
    ViewHandler handler(options, scene_of(options, globals), std::move(datasets));
    boost::asio::io_context io;
    web::EventHub events;  // nothing happens here, but the GUI may subscribe
    web::HttpApi api(io, options.address, options.port, "", handler, events, &web);
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code&, int) {
        api.close();
        io.stop();
    });
    std::cout << "grasp view: " << options.dataset.string() << " at http://" << options.address << ":" << api.port()
              << "/gui/?view=dataset (Ctrl-C ends)" << std::endl;
    io.run();
    return 0;
}

}  // namespace

void add_view_command(CLI::App& app, Globals& globals) {
    auto options = std::make_shared<ViewOptions>();
    auto* command = app.add_subcommand("view",
                                       "browse a dataset in the web GUI: the object, a gripper at each "
                                       "candidate; prints the URL and serves until Ctrl-C");
    command->add_option("dataset", options->dataset, "the dataset (YAML)")->required()->check(CLI::ExistingFile);
    command->add_option("--mesh", options->mesh, "the object's model (STL, PLY or OBJ), in the candidates' frame")
        ->check(CLI::ExistingFile);
    command->add_option("--mesh-scale", options->mesh_scale, "model units to metres (0.001 for a model in mm)")
        ->capture_default_str()
        ->check(positive_number());
    command->add_option("--gripper", options->gripper, "a gripper description (configs/grippers) to draw")
        ->check(CLI::ExistingFile);
    command
        ->add_option("--gripper-urdf", options->gripper_urdf,
                     "the gripper's URDF, drawn at the candidate you pick (its DOFs set the registry's dof_joints)")
        ->check(CLI::ExistingFile);
    command
        ->add_option("--gripper-urdf-tcp", options->gripper_urdf_tcp,
                     "the TCP in the URDF's root frame: x y z qx qy qz qw")
        ->expected(7);
    command
        ->add_option("--evaluation", options->evaluation,
                     "an evaluation report (grasp evaluate --json) to colour candidates by outcome")
        ->check(CLI::ExistingFile);
    command->add_option("--port", options->port, "the port (0 picks a free one)")->capture_default_str();
    command->callback([options, &globals] {
        try {
            globals.exit_code = run_view(*options, globals);
        } catch (const InputError& e) {
            std::cerr << e.what() << "\n";
            globals.exit_code = 2;
        } catch (const std::system_error& e) {
            std::cerr << "grasp view: cannot listen on port " << options->port << ": " << e.what() << "\n";
            globals.exit_code = 1;
        }
    });
}

}  // namespace grasp::cli
