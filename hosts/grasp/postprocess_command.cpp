// grasp postprocess PIPELINE.yaml
#include "commands.hpp"

#include <grasp/postprocess/pipeline.hpp>
#include <grasp/util/logging.hpp>
#include <grasp/util/json_text.hpp>

#include <cstdio>
#include <iostream>

namespace grasp::cli {

void add_postprocess_command(CLI::App& app, Globals& globals) {
    auto* command = app.add_subcommand("postprocess", "run a post-processing pipeline (thesis Snippet 4.5 format)");
    struct Options {
        std::filesystem::path pipeline;
        std::filesystem::path output;
        std::filesystem::path log;
        bool dry_run = false;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    command->add_option("PIPELINE", options->pipeline, "pipeline file")->required()->check(CLI::ExistingFile);
    command->add_option("-o,--output", options->output, "write here instead of the file's output_file_path");
    command->add_option("--log", options->log, "log here too, instead of the file's output_log_path");
    command->add_flag("--dry-run", options->dry_run, "check everything and print the plan; run and write nothing");
    command->add_flag("--json", options->json, "print the per-step summary as JSON");
    command->callback([options, &globals] {
        const auto catalog = plugins::Catalog::discover(globals.plugin_dirs);
        postprocess::Pipeline pipeline = postprocess::load_pipeline(options->pipeline, catalog);
        if (!options->output.empty()) pipeline.output_file = options->output;
        if (!options->log.empty()) pipeline.log_file = options->log;
        const auto level = globals.log_level_given ? spdlog::default_logger()->level() : pipeline.log_level;
        configure_logging(level, options->dry_run ? std::nullopt : pipeline.log_file);

        const postprocess::RunResult result = postprocess::run_pipeline(pipeline, {options->dry_run, {}});
        if (options->json) {
            std::cout << json_text(postprocess::to_json(pipeline, result), 2) << "\n";
        } else if (options->dry_run) {
            std::cout << pipeline.file.string() << ": valid; " << pipeline.steps.size() << " steps would run:\n";
            for (const auto& step : pipeline.steps) {
                std::cout << "  " << step.order << " " << step.method << " (" << step.plugin.id << ") "
                          << step.config.dump() << "\n";
            }
            std::cout << "and would " << (pipeline.append ? "append to " : "write ") << pipeline.output_file.string()
                      << "; nothing was written\n";
        } else {
            std::cout << "order method             " << std::string(8, ' ')
                      << "in      out    added  removed     time\n";
            for (const auto& s : result.steps) {
                std::printf("%5lld %-18s %10zu %8zu %8zu %8zu %7.1f ms\n", s.order, s.method.c_str(), s.in, s.out,
                            s.added, s.removed, s.seconds * 1e3);
            }
            std::cout << result.output.candidates.size() << " candidates written to " << pipeline.output_file.string()
                      << "\n";
        }
        globals.exit_code = 0;
    });
}

}  // namespace grasp::cli
