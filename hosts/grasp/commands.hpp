// The `grasp` subcommands. Each adds itself to the app and sets `exit_code` when it runs: 0 ok, 1 failure,
// 2 usage (CLI11 reports usage errors itself).
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <vector>

namespace grasp::cli {

struct Globals {
    std::vector<std::filesystem::path> plugin_dirs;  // --plugin-dir, searched after the built-in folder
    std::vector<std::filesystem::path> registries;   // --registry, merged over the shipped registry
    bool log_level_given = false;                    // --log-level on the command line overrides a config's level
    int exit_code = 0;
};

// Option checks whose messages are short: CLI11's NonNegativeNumber prints its upper bound, DBL_MAX, in 309 digits,
// and an unsigned option silently wraps "-1" to 2^64 - 1.
inline CLI::Validator non_negative_number() {
    return CLI::Validator(
        [](std::string& text) {
            double value = 0.0;
            return CLI::detail::lexical_cast(text, value) && value >= 0.0 && value <= 1e300
                       ? std::string()
                       : "'" + text + "' is not a non-negative number";
        },
        "NONNEGATIVE");
}
inline CLI::Validator non_negative_integer() {
    return CLI::Validator(
        [](std::string& text) {
            return !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos
                       ? std::string()
                       : "'" + text + "' is not a non-negative integer";
        },
        "UINT");
}

void add_dataset_commands(CLI::App& app, Globals& globals);
void add_plugin_commands(CLI::App& app, Globals& globals);
void add_postprocess_command(CLI::App& app, Globals& globals);
void add_select_command(CLI::App& app, Globals& globals);
void add_demo_command(CLI::App& app, Globals& globals);
void add_synth_command(CLI::App& app, Globals& globals);

}  // namespace grasp::cli
