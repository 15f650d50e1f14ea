// Runs the conformance checks on plugin libraries, each check in its own child process with a timeout, so a
// crash, abort, hang or (under LeakSanitizer) leak is a failed check with its reason rather than the end of the run.
#pragma once

#include <grasp/conformance/checks.hpp>

#include <nlohmann/json.hpp>

#include <chrono>

namespace grasp::conformance {

struct RunOptions {
    bool in_process = false;  // for a debugger: no child processes, so no protection either
    std::chrono::duration<double> timeout{10.0};
    std::filesystem::path helper;  // the probe helper that runs one check: `helper check NAME PATH`
};

struct PluginReport {
    std::filesystem::path path;
    std::vector<CheckResult> checks;
    bool passed() const;
};

PluginReport run_suite(const std::filesystem::path& plugin, const RunOptions& options);

nlohmann::json to_json(const PluginReport& report);
std::string to_junit(const std::vector<PluginReport>& reports);

}  // namespace grasp::conformance
