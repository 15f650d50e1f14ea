// grasp synth CONFIG.yaml: fills a dataset for a (gripper, object) pair with a synthesis plugin, with a progress
// bar on a terminal; Ctrl-C cancels and writes nothing.
#include "commands.hpp"
#include "terminal.hpp"

#include <grasp/dataset/io.hpp>
#include <grasp/synthesis/synthesis_job.hpp>
#include <grasp/util/json_text.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>

namespace grasp::cli {

namespace {

double quantile(std::vector<double> sorted, double f) {
    if (sorted.empty()) return 0.0;
    std::sort(sorted.begin(), sorted.end());
    return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(f * static_cast<double>(sorted.size())))];
}

}  // namespace

void add_synth_command(CLI::App& app, Globals& globals) {
    auto* command =
        app.add_subcommand("synth", "synthesise grasp candidates for a mesh and a gripper (configs/synthesis)");
    struct Options {
        std::filesystem::path config;
        std::filesystem::path output;
        std::optional<uint64_t> seed;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    command->add_option("CONFIG", options->config, "synthesis job file")->required()->check(CLI::ExistingFile);
    command->add_option("-o,--output", options->output, "write the dataset here instead of the job's output");
    command->add_option("--seed", options->seed, "override the job's seed (as a job's seed: 0 .. 2^63 - 1)")
        ->check(whole_number<std::uint64_t>(0, std::numeric_limits<std::int64_t>::max()));
    command->add_flag("--json", options->json, "print the summary as JSON");
    command->callback([options, &globals] {
        const auto catalog = plugins::Catalog::discover(globals.plugin_dirs);
        synthesis::Job job = synthesis::load_job(options->config, catalog);
        if (!options->output.empty()) {
            if (const auto input = synthesis::input_named_by(job, options->output)) {
                throw CLI::ValidationError("--output", "'" + options->output.string() + "' is the " + *input +
                                                           ": writing it would overwrite it");
            }
            job.output = options->output;
        }
        if (options->seed) job.seed = *options->seed;

        const ProgressBar bar(!options->json);
        synthesis::Run run;
        {
            const InterruptGuard interrupt;
            run = synthesis::run_job(
                job, [&bar](double fraction, std::string_view stage) { bar.draw(fraction, stage); }, interrupt.flag());
        }
        bar.clear();
        if (run.cancelled) {
            std::fprintf(stderr, "grasp synth: cancelled after %.1f s with %zu candidates; nothing was written\n",
                         run.seconds, run.dataset.candidates.size());
            globals.exit_code = 130;
            return;
        }
        dataset::write_dataset(job.output, run.dataset);
        const auto& q = run.qualities;
        if (options->json) {
            nlohmann::json summary{{"plugin", job.plugin.name},     {"mesh", job.mesh.string()},
                                   {"output", job.output.string()}, {"candidates", run.dataset.candidates.size()},
                                   {"seconds", run.seconds},        {"seed", job.seed}};
            if (!q.empty()) {
                summary["quality"] = {{"min", quantile(q, 0.0)},
                                      {"p25", quantile(q, 0.25)},
                                      {"median", quantile(q, 0.5)},
                                      {"p75", quantile(q, 0.75)},
                                      {"max", quantile(q, 1.0)}};
            }
            std::cout << json_text(summary, 2) << "\n";
        } else {
            std::printf("%zu candidates from %s on %s in %.2f s (seed %llu), written to %s\n",
                        run.dataset.candidates.size(), job.plugin.name.c_str(), job.mesh.filename().string().c_str(),
                        run.seconds, static_cast<unsigned long long>(job.seed), job.output.string().c_str());
            if (!q.empty()) {
                std::printf("quality: min %.4g, p25 %.4g, median %.4g, p75 %.4g, max %.4g\n", quantile(q, 0.0),
                            quantile(q, 0.25), quantile(q, 0.5), quantile(q, 0.75), quantile(q, 1.0));
            }
        }
        globals.exit_code = 0;
    });
}

}  // namespace grasp::cli
