// The conformance checks a plugin library must pass (docs/conformance.md lists them with what they prove).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grasp::conformance {

enum class Outcome { pass, fail, skip };

std::string outcome_name(Outcome outcome);

struct CheckResult {
    std::string name;
    Outcome outcome = Outcome::fail;
    std::string detail;
    double seconds = 0.0;
};

// A check returns what it saw when the plugin passes; it throws when the plugin fails or the check does not apply
// (run_check turns that into the outcome).
using CheckFunction = std::string (*)(const std::filesystem::path& library);

struct CheckSpec {
    std::string name;
    std::vector<std::string> depends_on;  // skipped unless all of these passed
    std::string summary;
    CheckFunction function;
};

// Every check, in the order they run: the one table of names, dependencies, summaries and functions.
const std::vector<CheckSpec>& all_checks();

// Runs check `name` on the library at `path` in this process. A check that finds the plugin at fault returns
// fail with the reason; an exception (including one thrown through the ABI) is a fail too.
CheckResult run_check(const std::string& name, const std::filesystem::path& path);

}  // namespace grasp::conformance
