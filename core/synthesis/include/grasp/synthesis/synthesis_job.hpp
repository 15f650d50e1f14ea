// A synthesis job (`grasp synth CONFIG.yaml`): which synthesis plugin with which configuration, on which mesh (and
// its units), for which gripper, how many candidates at what minimum quality, with which seed, and where the
// dataset goes. Read with file:line:key errors; run through the plugin ABI with progress and cancellation.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/plugins/catalog.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>

namespace grasp::synthesis {

struct Job {
    std::filesystem::path file;
    plugins::PluginDescription plugin;
    nlohmann::json config;  // checked against the plugin's schema
    std::filesystem::path mesh;
    double mesh_scale = 1.0;                            // to metres
    nlohmann::json gripper = nlohmann::json::object();  // the gripper description, as JSON
    uint64_t max_candidates = 1000;
    double min_quality = 0.0;
    uint64_t seed = 1;
    std::filesystem::path output;
};

// Relative paths resolve beside the file, then among the shipped configs. Throws InputError with every problem
// (an output that is one of the job's inputs among them).
Job load_job(const std::filesystem::path& file, const plugins::Catalog& catalog);

// Which of the job's inputs `output` is ("job file", "object model"), if any: writing there would destroy it.
std::optional<std::string> input_named_by(const Job& job, const std::filesystem::path& output);

struct Run {
    dataset::Dataset dataset;
    bool cancelled = false;
    double seconds = 0.0;  // the plugin's synthesis, on the wall clock (mesh reading and plugin loading not included)
    double cpu_seconds = 0.0;       // ... in the process's CPU time, every thread's
    std::vector<double> qualities;  // of the candidates that carry one ("quality" among their extra keys)
};

// Runs the plugin; throws plugins::PluginError when it fails. Cancelled: what was made so far, `cancelled` set.
Run run_job(const Job& job, std::function<void(double fraction, std::string_view stage)> on_progress,
            std::shared_ptr<std::atomic<bool>> cancelled);

}  // namespace grasp::synthesis
