// grasp select --cascade C.yaml --dataset D.yaml --object-pose "x y z qx qy qz qw" --tcp-pose "..." ...
#include "commands.hpp"

#include <grasp/geometry/pose_json.hpp>
#include <grasp/scene/scene_files.hpp>
#include <grasp/selection/selector.hpp>
#include <grasp/util/json_text.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace grasp::cli {

namespace {

// A pose option as text (geometry::pose_from_text), refused as CLI11 refuses a bad value.
geometry::Pose parse_pose(const std::string& option, const std::string& text) {
    try {
        return geometry::pose_from_text(text, option);
    } catch (const geometry::PoseError& e) {
        throw CLI::ValidationError(option, e.problem());
    }
}

void print_human(const selection::Answer& answer) {
    if (const selection::RankedCandidate* best = answer.best()) {
        const auto& p = best->in_world.position;
        const auto& q = best->in_world.orientation;
        std::printf("best: %s  cost %.6g\n  pose in world: %.6g %.6g %.6g  %.6g %.6g %.6g %.6g\n", best->id.c_str(),
                    best->cost, p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
        const auto& a = best->approach_in_world.position;
        std::printf("  approach:      %.6g %.6g %.6g\n", a.x(), a.y(), a.z());
        for (const auto& [key, values] : best->details) {
            std::printf("  %s:", key.c_str());
            for (double value : values) std::printf(" %.6g", value);
            std::printf("\n");
        }
    } else {
        std::printf("no feasible candidate among %zu\n", answer.candidates);
    }
    std::printf("\nrank  %-16s %10s", "candidate", "cost");
    for (const auto& stage : answer.stages) std::printf(" %14s", stage.key.c_str());
    std::printf("\n");
    for (std::size_t r = 0; r < answer.ranking.size(); ++r) {
        std::printf("%4zu  %-16s %10.6g", r + 1, answer.ranking[r].id.c_str(), answer.ranking[r].cost);
        for (double term : answer.ranking[r].terms) {
            if (std::isnan(term)) {
                std::printf(" %14s", "-");
            } else {
                std::printf(" %14.6g", term);
            }
        }
        std::printf("\n");
    }
    std::printf("\nstage            evaluated  discarded  time\n");
    for (const auto& stage : answer.stages) {
        std::printf("%-16s %9zu %10zu  %.3f ms%s\n", stage.key.c_str(), stage.evaluated, stage.discarded,
                    stage.seconds * 1e3, stage.expensive ? "  (expensive: evaluated lazily)" : "");
        for (const auto& [reason, count] : stage.reasons) std::printf("%18s%zu: %s\n", "", count, reason.c_str());
    }
    std::printf("%zu candidates in %.3f ms\n", answer.candidates, answer.seconds * 1e3);
}

struct SelectOptions {
    std::filesystem::path cascade, dataset;
    std::string object_pose, tcp_pose;
    std::vector<std::string> frames;
    std::filesystem::path cloud, model;
    std::string cloud_frame;
    double model_scale = 1.0;
    std::size_t top = 5;
    std::size_t threads = 1;
    double approach = 0.1;
    bool all = false, json = false;
};

void run_select(const SelectOptions& options, Globals& globals);

}  // namespace

void add_select_command(CLI::App& app, Globals& globals) {
    auto* command = app.add_subcommand("select", "choose the best grasp for one request with a cascade (Snippet 4.11)");
    auto options = std::make_shared<SelectOptions>();
    command->add_option("--cascade", options->cascade, "cascade file")->required()->check(CLI::ExistingFile);
    command->add_option("--dataset", options->dataset, "dataset file")->required()->check(CLI::ExistingFile);
    command->add_option("--object-pose", options->object_pose, "object in the world: \"x y z qx qy qz qw\"")
        ->required();
    command->add_option("--tcp-pose", options->tcp_pose, "current TCP in the world: \"x y z qx qy qz qw\"")->required();
    command->add_option("--frame", options->frames,
                        "a named frame: NAME=\"x y z qx qy qz qw\" (in the world) or NAME@PARENT=... (repeatable)");
    command->add_option("--cloud", options->cloud, "the scene: a PCD or PLY point cloud (for collision)")
        ->check(CLI::ExistingFile);
    command->add_option("--cloud-frame", options->cloud_frame,
                        "the frame the cloud's points are in (default: the world)");
    command
        ->add_option("--model", options->model,
                     "the object model: PLY, STL, OBJ ... in the object frame (cog_distance, cobb_distance)")
        ->check(CLI::ExistingFile);
    command
        ->add_option("--model-scale", options->model_scale, "model units to metres (0.001 for mm, 0.0254 for inches)")
        ->capture_default_str()
        ->check(positive_number());
    command->add_option("--top", options->top, "how many candidates to rank")
        ->capture_default_str()
        ->check(whole_number<std::size_t>(1));
    command
        ->add_option("--approach-distance", options->approach,
                     "metres back along the approach axis for the approach pose")
        ->capture_default_str()
        ->check(non_negative_number());
    command->add_option("--threads", options->threads, "threads for stages flagged thread-safe")
        ->capture_default_str()
        ->check(whole_number<std::size_t>(1, 64));
    command->add_flag("--all", options->all, "evaluate every stage on every candidate (no lazy evaluation)");
    command->add_flag("--json", options->json, "print the answer as JSON");
    // Exit codes: 0 chosen, 1 none feasible, 2 bad input (options, cascade, dataset, request), 3 a plugin failed.
    command->callback([options, &globals] {
        try {
            run_select(*options, globals);
        } catch (const InputError& e) {
            std::cerr << e.what() << "\n";
            globals.exit_code = 2;
        } catch (const CLI::ValidationError&) {
            throw;  // CLI11 reports it, exit 2
        } catch (const plugins::PluginError& e) {
            std::cerr << "grasp select: " << e.what() << "\n";
            globals.exit_code = 3;
        }
    });
}

namespace {

void run_select(const SelectOptions& options, Globals& globals) {
    selection::Request request;
    request.object_in_world = parse_pose("--object-pose", options.object_pose);
    request.tcp_in_world = parse_pose("--tcp-pose", options.tcp_pose);
    for (const std::string& frame : options.frames) {
        const std::size_t equals = frame.find('=');
        if (equals == std::string::npos || equals == 0)
            throw CLI::ValidationError("--frame", "expected NAME=\"x y z qx qy qz qw\", got \"" + frame + "\"");
        std::string name = frame.substr(0, equals), parent;
        if (const std::size_t at = name.find('@'); at != std::string::npos) {
            parent = name.substr(at + 1);
            name = name.substr(0, at);
        }
        request.frames.push_back({name, parent, parse_pose("--frame " + name, frame.substr(equals + 1))});
    }
    request.top_k = options.top;
    request.threads = options.threads;
    request.evaluate_all = options.all;
    request.approach_distance = options.approach;

    const auto catalog = plugins::Catalog::discover(globals.plugin_dirs);
    selection::Selector selector(selection::load_cascade(options.cascade, catalog));
    request.dataset = selection::PreparedDataset::load(options.dataset);
    std::optional<scene::PointCloud> cloud;
    std::optional<scene::Mesh> model;
    grasp_point_cloud_view cloud_view{};
    grasp_mesh_view model_view{};
    if (!options.cloud.empty()) {
        cloud = scene::read_point_cloud(options.cloud, options.cloud_frame);
        cloud_view = cloud->view();
        request.scene_cloud = &cloud_view;
    }
    if (!options.model.empty()) {
        model = scene::read_mesh(options.model, options.model_scale);
        model_view = model->view();
        request.object_model = &model_view;
    }
    const selection::Answer answer = selector.select(request);
    if (options.json) {
        std::cout << json_text(selection::to_json(answer, *request.dataset), 2) << "\n";
    } else {
        print_human(answer);
    }
    globals.exit_code = answer.feasible ? 0 : 1;
}

}  // namespace

}  // namespace grasp::cli
