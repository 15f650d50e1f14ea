// The post-processing pipeline (thesis §4.1.4, docs/domain.md §6): a YAML file names `<order>_<METHOD>` steps, each a
// post-processing plugin, run in integer order on one dataset; the first is a loader.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/plugins/catalog.hpp>
#include <grasp/plugins/steps.hpp>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace grasp::postprocess {

using Step = plugins::Step;

struct Pipeline {
    std::filesystem::path file;
    std::filesystem::path output_file;              // resolved; never empty
    std::optional<std::filesystem::path> log_file;  // resolved; none when output_log_path is empty
    bool append = false;                            // apm_mode
    spdlog::level::level_enum log_level = spdlog::level::info;
    std::vector<Step> steps;  // in run order
};

// Reads and checks a pipeline file: keys, orders, methods (found in `catalog` by name among post-processing
// plugins), each step's parameters against its plugin's schema. Throws InputError with every problem found.
Pipeline load_pipeline(const std::filesystem::path& file, const plugins::Catalog& catalog);

struct StepSummary {
    long long order = 0;
    std::string method;
    std::size_t in = 0;
    std::size_t out = 0;
    std::size_t added = 0;    // outputs that are new (loaded) or replicas beyond the first use of a source
    std::size_t removed = 0;  // inputs no output derives from
    double seconds = 0.0;
};

struct RunOptions {
    bool dry_run = false;                             // create every plugin, run nothing, write nothing
    std::function<void(const StepSummary&)> on_step;  // after each step (progress, measurements)
};

struct RunResult {
    std::vector<StepSummary> steps;
    dataset::Dataset output;  // renumbered candidate_0 ... in output order (after existing ones when appending)
    std::size_t kept_from_existing = 0;
    bool written = false;
};

// Runs the pipeline and writes its output atomically. A failing step throws plugins::PluginError naming it.
RunResult run_pipeline(const Pipeline& pipeline, const RunOptions& options = {});

nlohmann::json to_json(const Pipeline& pipeline, const RunResult& result);

}  // namespace grasp::postprocess
