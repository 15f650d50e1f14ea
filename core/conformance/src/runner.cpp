#include <grasp/conformance/runner.hpp>

#include "check_support.hpp"

#include <grasp/util/process.hpp>
#include <grasp/util/temporary_folder.hpp>
#include <grasp/util/xml_text.hpp>

#include <map>

namespace grasp::conformance {

namespace {

// The first lines of a child's stderr, enough to say what LeakSanitizer or an abort said.
std::string stderr_excerpt(const std::string& text) {
    std::string excerpt;
    std::size_t lines = 0;
    for (std::size_t start = 0; start < text.size() && lines < 3;) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        if (!line.empty() && line.find_first_not_of("= ") != std::string::npos) {
            excerpt += (excerpt.empty() ? "" : " | ") + line;
            ++lines;
        }
        start = end + 1;
    }
    return excerpt;
}

CheckResult run_in_child(const CheckSpec& check, const std::filesystem::path& plugin, const RunOptions& options) {
    CheckResult result{check.name, Outcome::fail, "", 0.0};
    const TemporaryFolder scratch("grasp-conformance-scratch-");
    const ProcessResult process = run_process({options.helper.string(), "check", check.name, plugin.string()},
                                              {options.timeout, {{detail::scratch_variable, scratch.path().string()}}});
    result.seconds = process.elapsed.count();
    nlohmann::json answer = nlohmann::json::parse(process.standard_output, nullptr, false);
    if (process.succeeded() && answer.is_object() && answer.contains("outcome")) {
        const std::string outcome = answer.value("outcome", "fail");
        result.outcome = outcome == "pass" ? Outcome::pass : outcome == "skip" ? Outcome::skip : Outcome::fail;
        result.detail = answer.value("detail", "");
        return result;
    }
    std::string why = process.signal != 0 ? "crashed: " + process.describe_end() : process.describe_end();
    if (!process.timed_out && process.signal == 0 && answer.is_object()) {
        why = "passed its own test, then " + why;  // e.g. LeakSanitizer found a leak at exit
    }
    const std::string excerpt = stderr_excerpt(process.standard_error);
    result.detail = why + (excerpt.empty() ? "" : ": " + excerpt);
    return result;
}

}  // namespace

bool PluginReport::passed() const {
    return std::none_of(checks.begin(), checks.end(),
                        [](const CheckResult& c) { return c.outcome == Outcome::fail; }) &&
           std::any_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.outcome == Outcome::pass; });
}

PluginReport run_suite(const std::filesystem::path& named, const RunOptions& options) {
    PluginReport report{named, {}};
    // An absolute path: dlopen searches the system's library path for a name without a slash.
    const std::filesystem::path plugin = std::filesystem::absolute(named);
    std::map<std::string, Outcome> outcomes;
    std::map<std::string, bool> blocked;  // failed, or skipped because of a failure
    for (const CheckSpec& check : all_checks()) {
        std::string blocker;
        for (const std::string& dependency : check.depends_on) {
            if (blocked[dependency]) {
                blocker = dependency;
                break;
            }
        }
        CheckResult result;
        if (!blocker.empty()) {
            result = {check.name, Outcome::skip, "skipped: depends on " + blocker + ", which did not pass", 0.0};
            blocked[check.name] = true;
        } else {
            result = options.in_process ? run_check(check.name, plugin) : run_in_child(check, plugin, options);
            blocked[check.name] = result.outcome == Outcome::fail;
        }
        report.checks.push_back(std::move(result));
    }
    return report;
}

nlohmann::json to_json(const PluginReport& report) {
    nlohmann::json checks = nlohmann::json::array();
    for (const CheckResult& c : report.checks) {
        // A skipped check neither passed nor failed: null, so that a script reading "passed" does not count it.
        const nlohmann::json passed =
            c.outcome == Outcome::skip ? nlohmann::json() : nlohmann::json(c.outcome == Outcome::pass);
        checks.push_back({{"name", c.name},
                          {"passed", passed},
                          {"outcome", outcome_name(c.outcome)},
                          {"detail", c.detail},
                          {"seconds", c.seconds}});
    }
    return {{"plugin", report.path.string()}, {"passed", report.passed()}, {"checks", checks}};
}

std::string to_junit(const std::vector<PluginReport>& reports) {
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"grasp conformance\">\n";
    for (const PluginReport& report : reports) {
        std::size_t failures = 0;
        std::size_t skipped = 0;
        for (const CheckResult& c : report.checks) {
            failures += c.outcome == Outcome::fail;
            skipped += c.outcome == Outcome::skip;
        }
        xml += "  <testsuite name=\"" + xml_escaped(report.path.string()) + "\" tests=\"" +
               std::to_string(report.checks.size()) + "\" failures=\"" + std::to_string(failures) + "\" skipped=\"" +
               std::to_string(skipped) + "\">\n";
        for (const CheckResult& c : report.checks) {
            xml += "    <testcase classname=\"" + xml_escaped(report.path.filename().string()) + "\" name=\"" +
                   xml_escaped(c.name) + "\" time=\"" + std::to_string(c.seconds) + "\"";
            if (c.outcome == Outcome::pass) {
                xml += "/>\n";
            } else {
                const char* tag = c.outcome == Outcome::fail ? "failure" : "skipped";
                xml +=
                    ">\n      <" + std::string(tag) + " message=\"" + xml_escaped(c.detail) + "\"/>\n    </testcase>\n";
            }
        }
        xml += "  </testsuite>\n";
    }
    return xml + "</testsuites>\n";
}

}  // namespace grasp::conformance
