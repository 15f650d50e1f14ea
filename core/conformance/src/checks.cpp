#include <grasp/conformance/checks.hpp>

#include "check_support.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

namespace grasp::conformance {

std::string outcome_name(Outcome outcome) {
    switch (outcome) {
    case Outcome::pass:
        return "pass";
    case Outcome::skip:
        return "skip";
    default:
        return "fail";
    }
}

const std::vector<CheckSpec>& all_checks() {
    using namespace detail;
    static const std::vector<CheckSpec> checks{
        {"library.loads",
         {},
         "loads with RTLD_NOW | RTLD_LOCAL (every symbol resolves, no constructor crashes)",
         library_loads},
        {"library.exports_only_entry",
         {"library.loads"},
         "exports nothing besides grasp_plugin_entry",
         library_exports_only_entry},
        {"entry.symbol", {"library.loads"}, "grasp_plugin_entry is present", entry_symbol},
        {"entry.version", {"entry.symbol"}, "the entry is not NULL and its ABI version is compatible", entry_version},
        {"entry.factory",
         {"entry.version"},
         "init/deinit pair, the factory is found, unknown factory ids refused",
         entry_factory},
        {"descriptor.fields",
         {"entry.factory"},
         "every descriptor is complete: reverse-DNS id, semver, kind, license",
         descriptor_fields},
        {"descriptor.unique_ids", {"descriptor.fields"}, "ids and kind/name pairs are unique", descriptor_unique_ids},
        {"descriptor.config_schema",
         {"descriptor.fields"},
         "each schema is a usable JSON Schema whose defaults satisfy it",
         descriptor_config_schema},
        {"lifecycle.create_destroy",
         {"descriptor.config_schema"},
         "create/destroy many times; interfaces match the kind",
         lifecycle_create_destroy},
        {"lifecycle.unknown_id",
         {"entry.factory"},
         "unknown plugin ids are refused with a message",
         lifecycle_unknown_id},
        {"lifecycle.no_leak", {"lifecycle.create_destroy"}, "create/destroy does not grow the heap", lifecycle_no_leak},
        {"config.refuses_malformed",
         {"lifecycle.create_destroy"},
         "malformed and wrong-typed configs refused with a message",
         config_refuses_malformed},
        {"config.fuzz",
         {"lifecycle.create_destroy"},
         "random schema-valid configs are accepted or refused cleanly",
         config_fuzz},
        {"kind.contract",
         {"lifecycle.create_destroy"},
         "the kind's behavioural contract on valid input",
         kind_contract},
        {"kind.robustness",
         {"kind.contract"},
         "empty, non-finite, huge and reordered input; cancellation; determinism",
         kind_robustness},
        {"kind.thread_safety",
         {"kind.contract"},
         "plugins flagged thread-safe give the same results from two threads",
         kind_thread_safety}};
    return checks;
}

CheckResult run_check(const std::string& name, const std::filesystem::path& path) {
    CheckResult result{name, Outcome::fail, "", 0.0};
    const auto start = std::chrono::steady_clock::now();
    const auto& checks = all_checks();
    const auto check = std::find_if(checks.begin(), checks.end(), [&](const CheckSpec& c) { return c.name == name; });
    if (check == checks.end()) {
        result.detail = "no such check";
        return result;
    }
    try {
        const detail::ScratchFolder scratch;
        result.detail = check->function(path);
        result.outcome = Outcome::pass;
    } catch (const detail::Failure& failure) {
        result.detail = failure.reason;
    } catch (const detail::NotApplicable& skip) {
        result.outcome = Outcome::skip;
        result.detail = "not applicable: " + skip.reason;
    } catch (const std::exception& e) {
        result.detail = std::string("exception: ") + e.what();
    } catch (...) {
        result.detail = "an exception of unknown type crossed the plugin boundary";
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace grasp::conformance
