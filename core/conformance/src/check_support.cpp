#include "check_support.hpp"

#include <grasp/config/json_schema.hpp>
#include <grasp/dataset/sample_candidates.hpp>

#include <array>
#include <cstdlib>
#include <random>

namespace grasp::conformance::detail {

std::vector<dataset::Candidate> random_candidates(std::size_t count, uint32_t seed) {
    dataset::CandidateSampling sampling;
    sampling.prototype.method_type = 5;
    sampling.prototype.gripper_type = 1;
    sampling.prototype.gripper_parameters = {125, 0.085, 0.14, 0.11, 0.14, 3};
    sampling.prototype.dofs = {0.05};
    return dataset::sample_candidates(count, seed, sampling);
}

Cube cube_mesh() {
    const float h = 0.025f;
    Cube cube;
    for (int i = 0; i < 8; ++i) {
        cube.vertices.insert(cube.vertices.end(), {(i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h});
    }
    cube.triangles = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                      2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return cube;
}

Scene::Scene() {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> coordinate(-0.5f, 0.5f);
    for (int i = 0; i < 3000; ++i) points.push_back(coordinate(random));
    cloud = {points.data(), points.size() / 3, 3 * sizeof(float), nullptr, 0, ""};
    model_view = model.view();
    frames.push_back({"picking_box_center", "", {{0.5, 0.0, 0.0}, {0, 0, 0, 1}}});
    frames.push_back({"base_link", "", {{0.0, 0.0, 0.0}, {0, 0, 0, 1}}});
    context.struct_size = sizeof(grasp_scoring_context);
    context.object_in_world = {{0.5, 0.0, 0.02}, {0, 0, 0, 1}};
    context.tcp_in_world = {{0.3, 0.2, 0.4}, {1, 0, 0, 0}};  // pointing down
    context.frames = frames.data();
    context.frame_count = frames.size();
    context.scene_cloud = &cloud;
    context.object_model = &model_view;
}

Loaded load(const fs::path& path) {
    Loaded loaded;
    loaded.library = PluginLibrary::open(path);
    loaded.descriptors = loaded.library->descriptors();
    expect(!loaded.descriptors.empty(), "the factory lists no plugin");
    return loaded;
}

json default_config(const grasp_plugin_descriptor& d) {
    return config::sample_config_of(json::parse(d.config_schema ? d.config_schema : "{}", nullptr, false));
}

std::unique_ptr<PluginInstance> create_default(const Loaded& loaded, const grasp_plugin_descriptor& d,
                                               plugins::HostOptions options) {
    try {
        return std::make_unique<PluginInstance>(loaded.library, d.id, default_config(d), std::move(options));
    } catch (const plugins::PluginError& e) {
        throw Failure{std::string("cannot create '") + d.id + "' with its schema's defaults: " + e.what()};
    }
}

RawCreate raw_create(const Loaded& loaded, const char* id, const char* config_json, const grasp_host* host) {
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    RawCreate result;
    const grasp_plugin_factory& factory = loaded.library->factory();
    result.status = factory.create(&factory, id, host, config_json, &result.plugin, &message);
    result.message = text.data();
    return result;
}

std::string plugin_label(const grasp_plugin_descriptor& d) { return std::string("'") + (d.id ? d.id : "?") + "'"; }

namespace {
fs::path running_scratch;
}

ScratchFolder::ScratchFolder() {
    const char* given = std::getenv(scratch_variable);
    if (given != nullptr && *given != '\0' && fs::is_directory(given)) {
        running_scratch = given;
    } else {
        own_.emplace("grasp-conformance-scratch-");
        running_scratch = own_->path();
    }
}

ScratchFolder::~ScratchFolder() { running_scratch.clear(); }

fs::path ScratchFolder::current() { return running_scratch.empty() ? fs::temp_directory_path() : running_scratch; }

plugins::HostOptions scratch_options() {
    plugins::HostOptions options;
    options.config_dir = ScratchFolder::current();
    return options;
}

}  // namespace grasp::conformance::detail
