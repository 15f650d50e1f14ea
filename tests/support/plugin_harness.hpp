// Test helpers: paths of the built tree, and drivers that call a real plugin library through the core's loader.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/plugins/instance.hpp>
#include <grasp/util/process.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace grasp::harness {

std::filesystem::path build_dir();
std::filesystem::path source_dir();
std::filesystem::path grasp_binary();
std::filesystem::path program(const std::string& name);  // a built program in bin/, e.g. "tracker-sim"
std::filesystem::path probe_helper();
std::filesystem::path builtin_plugin(const std::string& file_stem);  // e.g. "grasp_scoring_euclidean"
std::filesystem::path broken_plugin_dir();                           // the deliberately broken plugins
std::filesystem::path broken_plugin(const std::string& kind);        // e.g. "crash_in_entry"
std::filesystem::path fixture_plugin_dir();                          // well-behaved plugins for engine tests

// A fresh, empty folder under the system's temporary directory, removed when the object dies.
class TemporaryFolder {
public:
    TemporaryFolder();
    ~TemporaryFolder();
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

ProcessResult run_grasp(const std::vector<std::string>& arguments,
                        std::vector<std::pair<std::string, std::string>> environment = {});

// The library's first plugin, created with `config`.
std::unique_ptr<plugins::PluginInstance> make_instance(const std::filesystem::path& library,
                                                       const nlohmann::json& config = nlohmann::json::object(),
                                                       plugins::HostOptions options = {});
// Why creating the library's first plugin with `config` fails (the PluginError's text), or "accepted".
std::string creation_refusal(const std::filesystem::path& library, const nlohmann::json& config);
// The plugin called `name` in a library that holds several.
std::unique_ptr<plugins::PluginInstance> make_named_instance(const std::filesystem::path& library,
                                                             const std::string& name,
                                                             const nlohmann::json& config = nlohmann::json::object());

struct SynthesisRun {
    grasp_status status = GRASP_OK;
    std::vector<dataset::Candidate> candidates;
    std::string message;  // the plugin's, when it failed
};

// One synthesis call of `instance` on `mesh` with the gripper description `gripper`.
SynthesisRun synthesize(plugins::PluginInstance& instance, const grasp_mesh_view& mesh, const nlohmann::json& gripper,
                        uint64_t seed, uint64_t max_candidates, double min_quality = 0.0);

// The value of a candidate's top-level extra key as a number (a test failure when it has none).
double extra_number(const dataset::Candidate& candidate, const std::string& key);

dataset::Candidate make_candidate(const Eigen::Vector3d& position,
                                  const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity(),
                                  const std::string& parent_frame = "");

grasp_scoring_context make_context(const geometry::Pose& object_in_world, const geometry::Pose& tcp_in_world);

struct ScoreResult {
    grasp_status status = GRASP_OK;
    std::string message;
    std::vector<double> costs;
    std::vector<int32_t> verdicts;
    std::map<std::pair<uint64_t, std::string>, std::vector<double>> details;  // (candidate, key) → values
};
ScoreResult score(const plugins::PluginInstance& scorer, const grasp_scoring_context& context,
                  const std::vector<dataset::Candidate>& candidates);

struct ProcessedDataset {
    grasp_status status = GRASP_OK;
    std::string message;
    std::vector<dataset::Candidate> candidates;
    std::vector<std::string> origins;  // what the plugin said each candidate came from
};
ProcessedDataset process(const plugins::PluginInstance& step, const std::vector<dataset::Candidate>& input);

}  // namespace grasp::harness
