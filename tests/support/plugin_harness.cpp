#include "plugin_harness.hpp"

#include <grasp/plugins/candidate_views.hpp>

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <random>

namespace grasp::harness {

namespace fs = std::filesystem;

fs::path build_dir() { return GRASP_BUILD_DIR; }
fs::path source_dir() { return GRASP_SOURCE_DIR; }
fs::path grasp_binary() { return program("grasp"); }
fs::path program(const std::string& name) { return build_dir() / "bin" / name; }
fs::path probe_helper() { return build_dir() / "libexec" / "grasp" / "grasp-plugin-probe"; }
fs::path builtin_plugin(const std::string& file_stem) {
    return build_dir() / "lib" / "grasp" / "plugins" / (file_stem + ".so");
}
fs::path fixture_plugin_dir() { return GRASP_FIXTURE_PLUGIN_DIR; }
fs::path broken_plugin_dir() { return GRASP_BROKEN_PLUGIN_DIR; }
fs::path broken_plugin(const std::string& kind) { return broken_plugin_dir() / ("broken_" + kind + ".so"); }

TemporaryFolder::TemporaryFolder() {
    std::random_device seed;
    path_ = fs::temp_directory_path() / ("grasp-test-" + std::to_string(seed()) + std::to_string(seed()));
    fs::create_directories(path_);
}

TemporaryFolder::~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
}

ProcessResult run_grasp(const std::vector<std::string>& arguments,
                        std::vector<std::pair<std::string, std::string>> environment) {
    std::vector<std::string> argv{grasp_binary().string()};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    return run_process(argv, {std::chrono::seconds(120), std::move(environment)});
}

std::unique_ptr<plugins::PluginInstance> make_instance(const fs::path& library, const nlohmann::json& config,
                                                       plugins::HostOptions options) {
    auto loaded = plugins::PluginLibrary::open(library);
    const std::string id = loaded->descriptors().at(0)->id;
    return std::make_unique<plugins::PluginInstance>(loaded, id, config, std::move(options));
}

std::string creation_refusal(const fs::path& library, const nlohmann::json& config) {
    try {
        make_instance(library, config);
    } catch (const plugins::PluginError& e) {
        return e.what();
    }
    return "accepted";
}

std::unique_ptr<plugins::PluginInstance> make_named_instance(const fs::path& library, const std::string& name,
                                                             const nlohmann::json& config) {
    auto loaded = plugins::PluginLibrary::open(library);
    for (const grasp_plugin_descriptor* descriptor : loaded->descriptors()) {
        if (descriptor->name == name) return std::make_unique<plugins::PluginInstance>(loaded, descriptor->id, config);
    }
    throw std::runtime_error(library.string() + " has no plugin named " + name);
}

dataset::Candidate make_candidate(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                                  const std::string& parent_frame) {
    dataset::Candidate candidate;
    candidate.id = "candidate_0";
    candidate.method_type = 2;
    candidate.gripper_type = 1;
    candidate.gripper_parameters = {125, 0.085, 0.14, 0.11, 0.14, 3};
    candidate.dofs = {0.05};
    candidate.parent_frame_id = parent_frame;
    candidate.pose = {position, orientation};
    return candidate;
}

grasp_scoring_context make_context(const geometry::Pose& object_in_world, const geometry::Pose& tcp_in_world) {
    grasp_scoring_context context{};
    context.struct_size = sizeof(grasp_scoring_context);
    context.object_in_world = geometry::to_abi(object_in_world);
    context.tcp_in_world = geometry::to_abi(tcp_in_world);
    return context;
}

ScoreResult score(const plugins::PluginInstance& scorer, const grasp_scoring_context& context,
                  const std::vector<dataset::Candidate>& candidates) {
    const auto& interface = scorer.interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID);
    const plugins::CandidateViews views(candidates);
    const grasp_candidate_array array = views.array();
    ScoreResult result;
    // NaN, not 0: a test of "cost == 0" must not pass on a cost the plugin never wrote.
    result.costs.assign(candidates.size(), std::numeric_limits<double>::quiet_NaN());
    result.verdicts.assign(candidates.size(), -1);
    grasp_scoring_output output{
        result.costs.data(), result.verdicts.data(), candidates.size(), &result.details,
        [](void* details, uint64_t index, const char* key, const double* values, uint64_t count) -> grasp_status {
            (*static_cast<decltype(ScoreResult::details)*>(details))[{index, key}].assign(values, values + count);
            return GRASP_OK;
        }};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    result.status = interface.prepare(scorer.raw(), &context, &message);
    if (result.status == GRASP_OK) result.status = interface.score(scorer.raw(), &context, &array, &output, &message);
    result.message = text.data();
    return result;
}

ProcessedDataset process(const plugins::PluginInstance& step, const std::vector<dataset::Candidate>& input) {
    const auto& interface = step.interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID);
    const plugins::CandidateViews views(input);
    plugins::CandidateCollector collector(&input, &views);
    const grasp_dataset_view view{sizeof(grasp_dataset_view), 0, "test", views.array()};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    ProcessedDataset result;
    result.status = interface.process(step.raw(), &view, collector.sink(), &message);
    result.message = text[0] ? text.data() : collector.first_error();
    result.candidates = std::move(collector.candidates());
    result.origins = collector.origins();
    return result;
}

SynthesisRun synthesize(plugins::PluginInstance& instance, const grasp_mesh_view& mesh, const nlohmann::json& gripper,
                        uint64_t seed, uint64_t max_candidates, double min_quality) {
    const std::string gripper_json = gripper.dump();
    const grasp_synthesis_request request{
        sizeof(grasp_synthesis_request), 0, &mesh, gripper_json.c_str(), seed, max_candidates, min_quality};
    plugins::CandidateCollector collector;
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    SynthesisRun run;
    run.status = instance.interface<grasp_synthesis_interface>(GRASP_SYNTHESIS_INTERFACE_ID)
                     .synthesize(instance.raw(), &request, collector.sink(), &message);
    run.message = text.data();
    run.candidates = std::move(collector.candidates());
    return run;
}

double extra_number(const dataset::Candidate& candidate, const std::string& key) {
    for (const auto& e : candidate.extras) {
        if (e.section.empty() && e.key == key) return e.value.as<double>();
    }
    ADD_FAILURE() << "no extra key " << key;
    return 0.0;
}

}  // namespace grasp::harness
