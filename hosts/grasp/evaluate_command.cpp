// grasp evaluate EVAL.yaml: the evaluation standard (docs/evaluation.md) on datasets, in physics: the four rates
// with their intervals, the outcome codes and how ε's ranking compares with the trials'. A progress bar on a terminal;
// Ctrl-C stops between trials and writes nothing.
#include "commands.hpp"
#include "terminal.hpp"

#include <grasp/dataset/io.hpp>
#include <grasp/evaluation/evaluation.hpp>
#include <grasp/evaluation/html_report.hpp>
#include <grasp/plugins/catalog.hpp>
#include <grasp/selection/selector.hpp>
#include <grasp/synthesis/synthesis_job.hpp>
#include <grasp/util/atomic_file.hpp>
#include <grasp/util/json_text.hpp>
#include <grasp/util/temporary_folder.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

namespace grasp::cli {

namespace {

void print_text(const evaluation::Report& report) {
    for (const evaluation::DatasetReport& d : report.datasets) {
        std::printf("%s: %zu candidates, %.2f s a trial\n", d.dataset.filename().string().c_str(), d.candidates.size(),
                    d.seconds_per_trial);
        for (const evaluation::RateReport& r : d.rates) {
            const double rate = r.trials ? static_cast<double>(r.passed) / static_cast<double>(r.trials) : 0.0;
            std::printf("  %s %5.1f %%  [%5.1f, %5.1f] (Wilson 95 %%)  %llu of %llu trials\n", r.name.c_str(),
                        100.0 * rate, 100.0 * r.interval.low, 100.0 * r.interval.high,
                        static_cast<unsigned long long>(r.passed), static_cast<unsigned long long>(r.trials));
        }
        std::printf("  outcomes:");
        for (const auto& [code, count] : d.outcomes) std::printf(" %s %d", code.c_str(), count);
        std::printf("\n");
        if (d.synthesis) {
            std::printf("  Offline-GPT: %s made %zu candidates in %.2f s (%.2f s CPU), %.2f ms a candidate\n",
                        d.synthesis->plugin.c_str(), d.synthesis->candidates, d.synthesis->seconds,
                        d.synthesis->cpu_seconds, d.synthesis->seconds_per_candidate() * 1e3);
        }
        if (d.selection) {
            std::printf("  the top %zu of the selection, chosen in %.2f ms (Run-GPT)\n", d.selection->ranking.size(),
                        d.selection->seconds * 1e3);
        }
        if (d.epsilon_rank_correlation) {
            std::printf("  epsilon against simulated success: Spearman %.2f\n", *d.epsilon_rank_correlation);
        }
        if (d.real) {
            std::printf("  real trials: %zu from %zu log(s)\n", d.real->trials, d.real->logs.size());
            for (const evaluation::Agreement& a : d.real->agreement) {
                std::printf(
                    "    %s: on %d candidates, the simulator agrees with the robot on %d, the analytic "
                    "model on %d\n",
                    a.rate.c_str(), a.candidates, a.simulated_agrees, a.analytic_agrees);
            }
            for (const std::string& id : d.real->unknown_candidates) {
                std::printf("    %s is not in the dataset: not compared\n", id.c_str());
            }
        }
    }
}

struct MadeDataset {
    dataset::Dataset dataset;
    std::filesystem::path file_name;  // the job's output's
    evaluation::Synthesised timing;
};

// Runs the evaluation's synthesis job, timed (Offline-GPT). Refuses a job on another object than the evaluation's
// (its trials would judge grasps on a part they were not made for), and a report folder where the dataset would
// overwrite one of the job's inputs. Nothing when cancelled.
std::optional<MadeDataset> synthesise(const evaluation::EvaluationFile& file, const plugins::Catalog& catalog,
                                      const ProgressBar& bar, const std::filesystem::path& report) {
    const evaluation::SynthesisSource& source = *file.synthesis;
    const synthesis::Job job = synthesis::load_job(source.job, catalog);
    std::error_code ignored;
    if (!std::filesystem::equivalent(job.mesh, file.mesh, ignored) ||
        std::abs(job.mesh_scale - file.mesh_scale) > 1e-12 * std::abs(job.mesh_scale)) {
        const auto scaled = [](const std::filesystem::path& mesh, double scale) {
            char text[32];
            std::snprintf(text, sizeof text, "%.9g", scale);
            return mesh.string() + " at scale " + text;
        };
        throw InputError(
            {{Severity::error, source.named_at, "synthesis",
              "the job synthesises on " + scaled(job.mesh, job.mesh_scale) + "; object/mesh is " +
                  scaled(file.mesh, file.mesh_scale) + ": the trials would judge the grasps on another object"}});
    }
    if (const auto kept = report / job.output.filename(); !report.empty()) {
        if (const auto input = synthesis::input_named_by(job, kept)) {
            throw CLI::ValidationError("--report", "'" + kept.string() + "' is the synthesis job's " + *input +
                                                       ": writing the dataset there would overwrite it");
        }
    }
    const InterruptGuard interrupt;
    synthesis::Run run = synthesis::run_job(
        job, [&bar](double fraction, std::string_view stage) { bar.draw(fraction, stage); }, interrupt.flag());
    if (run.cancelled) return std::nullopt;
    MadeDataset made;
    made.timing = {source.job, job.plugin.name, run.dataset.candidates.size(), run.seconds, run.cpu_seconds};
    made.file_name = job.output.filename();
    made.dataset = std::move(run.dataset);
    return made;
}

// The evaluation's selection request on each dataset: what a robot would be given, and how long choosing it took.
std::vector<evaluation::Selected> run_selection(const evaluation::EvaluationFile& file,
                                                const plugins::Catalog& catalog) {
    const evaluation::SelectionRequest& wanted = *file.selection;
    selection::Selector selector(selection::load_cascade(wanted.cascade, catalog));
    std::vector<evaluation::Selected> chosen;
    for (const auto& dataset : file.datasets) {
        selection::Request request;
        request.object_in_world = wanted.object_in_world;
        request.tcp_in_world = wanted.tcp_in_world;
        request.top_k = wanted.top;
        request.dataset = selection::PreparedDataset::load(dataset);
        const selection::Answer answer = selector.select(request);
        evaluation::Selected selected;
        for (const auto& ranked : answer.ranking) selected.ranking.push_back(ranked.id);
        selected.seconds = answer.seconds;
        chosen.push_back(std::move(selected));
    }
    return chosen;
}

}  // namespace

void add_evaluate_command(CLI::App& app, Globals& globals) {
    auto* command = app.add_subcommand(
        "evaluate",
        "judge datasets by the evaluation standard in physics: GPSR, GRSR, GHSR, HGSR (docs/evaluation.md)");
    struct Options {
        std::filesystem::path config;
        std::filesystem::path report;
        std::optional<std::uint64_t> seed;
        std::optional<int> trials;
        std::vector<std::filesystem::path> datasets;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    command->add_option("EVAL", options->config, "evaluation file")->required()->check(CLI::ExistingFile);
    command->add_option("--report", options->report,
                        "also write the report into this folder: report.html (self-contained) and report.json");
    command->add_option("--seed", options->seed, "override the file's seed")
        ->check(whole_number<std::uint64_t>(0, std::numeric_limits<std::int64_t>::max()));
    command->add_option("--trials", options->trials, "override the file's trials per candidate")
        ->check(whole_number<int>(1, 100000));
    command->add_option("--dataset", options->datasets, "judge this dataset instead of the file's (repeatable)")
        ->check(CLI::ExistingFile);
    command->add_flag("--json", options->json, "print the report as JSON");
    command->callback([options, &globals] {
        evaluation::EvaluationFile file = evaluation::read_evaluation_file(options->config, options->datasets);
        if (options->seed) file.seed = *options->seed;
        if (options->trials) file.trials = *options->trials;
        if (!options->report.empty() && std::filesystem::exists(options->report) &&
            !std::filesystem::is_directory(options->report)) {
            throw CLI::ValidationError(
                "--report",
                "'" + options->report.string() + "' is a file; the report is a folder (report.html, report.json)");
        }
        const ProgressBar bar(!options->json);
        std::optional<plugins::Catalog> catalog;
        if (file.synthesis || file.selection) {
            catalog = plugins::Catalog::discover(globals.plugin_dirs);
        }
        std::optional<MadeDataset> made;
        // The dataset a synthesis job makes while it is evaluated lives in a folder of its own, removed however the
        // command ends: what the command keeps is written only once the evaluation is done.
        std::optional<TemporaryFolder> scratch;
        if (file.synthesis) {
            made = synthesise(file, *catalog, bar, options->report);
            bar.clear();
            if (!made) {
                std::fprintf(stderr, "grasp evaluate: cancelled during the synthesis; nothing was written\n");
                globals.exit_code = 130;
                return;
            }
            scratch.emplace("grasp-evaluate-");
            file.datasets = {scratch->path() / made->file_name};
            dataset::write_dataset(file.datasets.front(), made->dataset);
        }
        std::optional<std::vector<evaluation::Selected>> selected;
        if (file.selection) selected = run_selection(file, *catalog);
        const auto engine = physics::mujoco_engine();
        const dataset::Registry registry = load_registry(globals);
        std::optional<evaluation::Report> report;
        try {
            const InterruptGuard interrupt;
            report = evaluation::evaluate(
                file, *engine, registry,
                [&](std::size_t done, std::size_t total) {
                    if (done == 0 && !options->json) {
                        std::printf("evaluating %zu trials in %s\n", total, engine->name().c_str());
                        std::fflush(stdout);
                    }
                    bar.draw(total ? static_cast<double>(done) / static_cast<double>(total) : 1.0, "trials");
                    return !interrupt.requested();
                },
                selected ? &*selected : nullptr);
        } catch (const evaluation::Cancelled&) {
            bar.clear();
            std::fprintf(stderr, "grasp evaluate: cancelled; nothing was written\n");
            globals.exit_code = 130;
            return;
        }
        bar.clear();
        if (made) {
            evaluation::DatasetReport& d = report->datasets.front();
            d.synthesis = made->timing;
            d.dataset = options->report.empty() ? made->file_name : options->report / made->file_name;
        }
        const nlohmann::json json = evaluation::to_json(*report);
        if (!options->report.empty()) {
            std::filesystem::create_directories(options->report);
            if (made) dataset::write_dataset(options->report / made->file_name, made->dataset);
            write_file_atomically(options->report / "report.json", json_text(json, 2) + "\n");
            write_file_atomically(options->report / "report.html", evaluation::html_report(*report, file));
        }
        if (options->json) {
            std::cout << json_text(json, 2) << "\n";
        } else {
            print_text(*report);
            if (!options->report.empty()) {
                std::printf("report: %s\n", (options->report / "report.html").string().c_str());
            }
        }
        globals.exit_code = 0;
    });
}

}  // namespace grasp::cli
