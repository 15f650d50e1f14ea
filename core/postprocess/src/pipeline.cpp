#include <grasp/postprocess/pipeline.hpp>

#include <grasp/util/atomic_file.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/section.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/plugins/candidate_views.hpp>
#include <grasp/plugins/instance.hpp>
#include <grasp/plugins/steps.hpp>
#include <grasp/util/logging.hpp>

#include <array>
#include <chrono>
#include <set>

namespace grasp::postprocess {

namespace {

namespace fs = std::filesystem;

class PipelineReader {
public:
    PipelineReader(const fs::path& file, const plugins::Catalog& catalog) : file_(file), catalog_(catalog) {}

    Pipeline read() {
        const YAML::Node root = config::load_yaml_file(file_);
        Pipeline pipeline;
        pipeline.file = file_;
        config::Section top(root, "", file_, diagnostics_);
        if (!top.valid()) {
            top.error(root, "", "a pipeline file is a map with a 'pipeline' entry");
            throw InputError(diagnostics_);
        }
        const fs::path folder = file_.parent_path();
        const YAML::Node output_node = top.node()["output_file_path"];
        const YAML::Node log_node = top.node()["output_log_path"];
        const std::string output = top.text("output_file_path");
        pipeline.output_file =
            output.empty() ? folder / (file_.stem().string() + ".output.yaml") : resolve(folder, output);
        if (const std::string log = top.text("output_log_path"); !log.empty()) pipeline.log_file = resolve(folder, log);
        // Outputs must not overwrite the configuration they come from, or each other.
        const char* overwrites = "is the pipeline file itself: writing it would overwrite this configuration";
        if (is_same_file(pipeline.output_file, file_)) top.error(output_node, "output_file_path", overwrites);
        if (pipeline.log_file && is_same_file(*pipeline.log_file, file_)) {
            top.error(log_node, "output_log_path", overwrites);
        } else if (pipeline.log_file && is_same_file(*pipeline.log_file, pipeline.output_file)) {
            top.error(log_node, "output_log_path", "is the output dataset (output_file_path) too");
        }
        pipeline.append = top.flag("apm_mode", false);
        for (const char* key : {"ros_verbosity_level", "log_level"}) {
            const std::string level = top.text(key);
            if (level.empty()) continue;
            try {
                pipeline.log_level = parse_log_level(level);
            } catch (const std::invalid_argument& e) {
                top.error(top.node()[key], key, e.what());
            }
        }
        read_steps(top.take("pipeline"), root, pipeline);
        top.finish("apm_mode, output_file_path, output_log_path, pipeline, ros_verbosity_level, log_level");
        config::throw_in_file_order(diagnostics_);
        return pipeline;
    }

private:
    // What a pipeline writes: beside the file when relative.
    static fs::path resolve(const fs::path& folder, const std::string& path) {
        const fs::path given(path);
        return given.is_absolute() ? given : (folder / given).lexically_normal();
    }

    void read_steps(const YAML::Node& steps, const YAML::Node& root, Pipeline& pipeline) {
        if (!steps || !steps.IsMap() || steps.size() == 0) {
            error(steps ? steps : root, "pipeline", "expected a map of <order>_<METHOD> steps");
            return;
        }
        pipeline.steps = plugins::read_steps(
            steps, file_, {"pipeline/", "postprocessing", "post-processing", "METHOD", "1_DISTANCE_FILTER"}, catalog_,
            diagnostics_);
        if (!pipeline.steps.empty() && !has_errors(diagnostics_) &&
            !(pipeline.steps.front().plugin.flags & GRASP_FLAG_LOADER)) {
            const Step& first = pipeline.steps.front();
            diagnostics_.push_back({Severity::error, first.location, first.key,
                                    "the first step (lowest order) must be a loader such as LOAD_CANDIDATES"});
        }
    }

    void error(const YAML::Node& node, const std::string& key, const std::string& message) {
        diagnostics_.push_back({Severity::error, config::location_of(node, file_), key, message});
    }

    const fs::path& file_;
    const plugins::Catalog& catalog_;
    std::vector<Diagnostic> diagnostics_;
};

struct StepRun {
    std::vector<dataset::Candidate> candidates;
    StepSummary summary;
};

StepRun run_step(const Step& step, plugins::PluginInstance& instance, const std::vector<dataset::Candidate>& input,
                 const fs::path& source) {
    const auto& interface = instance.interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID);
    const plugins::CandidateViews views(input);
    const bool debug = spdlog::should_log(spdlog::level::debug);
    plugins::CandidateCollector collector(&input, &views, debug);
    const std::string source_text = source.string();
    const grasp_dataset_view view{sizeof(grasp_dataset_view), 0, source_text.c_str(), views.array()};
    std::array<char, 2048> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const auto start = std::chrono::steady_clock::now();
    const grasp_status status = interface.process(instance.raw(), &view, collector.sink(), &message);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (status != GRASP_OK || !collector.first_error().empty()) {
        const std::string why = text[0] ? std::string(text.data()) : collector.first_error();
        throw plugins::PluginError(step.key + " (" + step.plugin.path.string() + "): " + grasp_status_name(status) +
                                   (why.empty() ? "" : ": " + why));
    }
    StepRun run;
    run.candidates = std::move(collector.candidates());
    if (debug) {
        for (std::size_t i = 0; i < run.candidates.size(); ++i) {
            if (!collector.origins()[i].empty())
                spdlog::debug("{}: {} <- {}", step.key, run.candidates[i].id, collector.origins()[i]);
        }
    }
    std::vector<bool> used(input.size(), false);
    std::size_t derived = 0;
    for (const int64_t source_index : collector.source_indices()) {
        if (source_index >= 0 && !used[static_cast<std::size_t>(source_index)]) {
            used[static_cast<std::size_t>(source_index)] = true;
            ++derived;
        }
    }
    run.summary = {step.order,
                   step.method,
                   input.size(),
                   run.candidates.size(),
                   run.candidates.size() - derived,
                   input.size() - derived,
                   seconds};
    return run;
}

void renumber(std::vector<dataset::Candidate>& candidates, std::size_t first) {
    for (std::size_t i = 0; i < candidates.size(); ++i) candidates[i].id = dataset::candidate_id(first + i);
}

}  // namespace

Pipeline load_pipeline(const fs::path& file, const plugins::Catalog& catalog) {
    return PipelineReader(fs::absolute(file).lexically_normal(), catalog).read();
}

RunResult run_pipeline(const Pipeline& pipeline, const RunOptions& options) {
    RunResult result;
    std::vector<std::unique_ptr<plugins::PluginInstance>> instances;
    for (const Step& step : pipeline.steps) {
        plugins::HostOptions host;
        host.config_dir = pipeline.file.parent_path();
        instances.push_back(plugins::instantiate(step, host));
    }
    if (options.dry_run) return result;

    std::vector<dataset::Candidate> candidates;
    for (std::size_t i = 0; i < pipeline.steps.size(); ++i) {
        const Step& step = pipeline.steps[i];
        StepRun run = run_step(step, *instances[i], candidates, pipeline.file);
        const StepSummary& s = run.summary;
        spdlog::info("{:>3} {:<18} in {:>8}  out {:>8}  added {:>8}  removed {:>8}  {:>9.3f} ms", s.order, s.method,
                     s.in, s.out, s.added, s.removed, s.seconds * 1e3);
        result.steps.push_back(s);
        candidates = std::move(run.candidates);
        if (options.on_step) options.on_step(s);
    }

    if (pipeline.append && fs::exists(pipeline.output_file)) {
        result.output = dataset::load_dataset(pipeline.output_file);
        renumber(result.output.candidates, 0);
        result.kept_from_existing = result.output.candidates.size();
    }
    renumber(candidates, result.kept_from_existing);
    result.output.candidates.insert(result.output.candidates.end(), std::make_move_iterator(candidates.begin()),
                                    std::make_move_iterator(candidates.end()));
    dataset::write_dataset(pipeline.output_file, result.output);
    result.written = true;
    spdlog::info(
        "wrote {} candidates to {}{}", result.output.candidates.size(), pipeline.output_file.string(),
        result.kept_from_existing ? " (" + std::to_string(result.kept_from_existing) + " were already there)" : "");
    return result;
}

nlohmann::json to_json(const Pipeline& pipeline, const RunResult& result) {
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t i = 0; i < pipeline.steps.size(); ++i) {
        const Step& step = pipeline.steps[i];
        nlohmann::json entry{
            {"order", step.order}, {"method", step.method}, {"plugin", step.plugin.id}, {"config", step.config}};
        if (i < result.steps.size()) {
            const StepSummary& s = result.steps[i];
            entry.update(
                {{"in", s.in}, {"out", s.out}, {"added", s.added}, {"removed", s.removed}, {"seconds", s.seconds}});
        }
        steps.push_back(entry);
    }
    return {{"pipeline", pipeline.file.string()},
            {"output", pipeline.output_file.string()},
            {"append", pipeline.append},
            {"written", result.written},
            {"candidates", result.output.candidates.size()},
            {"steps", steps}};
}

}  // namespace grasp::postprocess
