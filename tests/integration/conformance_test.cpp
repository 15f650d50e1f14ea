// `grasp conformance` on the built-in plugins and on every deliberately broken one: each must be classified with
// the right failed check and reason, and the checks behind it skipped.
#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace grasp;
using nlohmann::json;

namespace {

// Under the sanitizers UndefinedBehaviorSanitizer reports the null store before it can crash (exit code 1), and
// LeakSanitizer catches a leak in the first check that creates an instance.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool sanitized = true;
#else
constexpr bool sanitized = false;
#endif

json run_conformance(const std::filesystem::path& plugin, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"conformance", "--json", plugin.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult result = harness::run_grasp(args);
    const json report = json::parse(result.standard_output, nullptr, false);
    EXPECT_FALSE(report.is_discarded()) << result.standard_output << result.standard_error;
    EXPECT_EQ(result.exit_code, report.value("passed", false) ? 0 : 1);
    return report;
}

const json& check(const json& report, const std::string& name) {
    for (const json& c : report.at("checks")) {
        if (c.at("name") == name) return c;
    }
    throw std::runtime_error("no check " + name);
}

std::string outcome(const json& report, const std::string& name) { return check(report, name).at("outcome"); }
std::string detail(const json& report, const std::string& name) { return check(report, name).at("detail"); }

struct Expectation {
    std::string plugin;
    std::string failing_check;
    std::string reason;         // a piece of the failed check's detail
    std::string skipped_after;  // a later check that must be skipped because of it ("" when none)
};

void PrintTo(const Expectation& e, std::ostream* out) { *out << e.plugin << " fails " << e.failing_check; }

class BrokenPlugin : public ::testing::TestWithParam<Expectation> {};

TEST_P(BrokenPlugin, IsClassifiedByTheRightCheck) {
    const Expectation& e = GetParam();
    const json report = run_conformance(harness::broken_plugin(e.plugin), {"--timeout", "3"});
    EXPECT_FALSE(report.at("passed"));
    EXPECT_EQ(outcome(report, e.failing_check), "fail") << report.dump(2);
    EXPECT_NE(detail(report, e.failing_check).find(e.reason), std::string::npos) << detail(report, e.failing_check);
    for (const json& c : report.at("checks")) {
        if (c.at("name") == e.failing_check) break;
        EXPECT_EQ(c.at("outcome"), "pass") << c.dump() << " comes before the failure and must pass";
    }
    if (!e.skipped_after.empty()) {
        EXPECT_EQ(outcome(report, e.skipped_after), "skip");
        EXPECT_TRUE(check(report, e.skipped_after).at("passed").is_null()) << "skipped is neither passed nor failed";
        EXPECT_NE(detail(report, e.skipped_after).find("depends on"), std::string::npos);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Conformance, BrokenPlugin,
    ::testing::Values(
        Expectation{"crash_in_entry", "entry.version",
                    sanitized ? "store to null pointer" : "crashed: killed by signal 11", "kind.contract"},
        Expectation{"abort_at_load", "library.loads", "signal 6", "entry.version"},
        Expectation{"hang_at_load", "library.loads", "timed out after 3 s", "entry.version"},
        Expectation{"hang_in_create", "lifecycle.create_destroy", "timed out after 3 s", "kind.contract"},
        Expectation{"null_entry", "entry.version", "returned NULL", "descriptor.fields"},
        Expectation{"future_abi", "entry.version", "built for ABI 1.99.0", "lifecycle.create_destroy"},
        Expectation{"missing_symbol", "library.loads", "undefined symbol", "entry.symbol"},
        Expectation{"throws_through_boundary", "lifecycle.create_destroy", "thrown across the C boundary",
                    "kind.contract"},
        Expectation{"writes_past_output", "kind.contract", "wrote past the end", "kind.robustness"},
        Expectation{"extra_export", "library.exports_only_entry", "grasp_test_exported_helper", ""},
        Expectation{"leaks_per_instance", "lifecycle.no_leak",
                    sanitized ? "LeakSanitizer found memory leaked" : "the heap grew", ""},
        Expectation{"no_entry", "entry.symbol", "has no symbol grasp_plugin_entry", "entry.version"},
        Expectation{"factory_for_any_id", "entry.factory", "get_factory of an unknown id", "descriptor.fields"},
        Expectation{"version_not_semver", "descriptor.fields", "version is not semver", "descriptor.unique_ids"},
        Expectation{"duplicate_ids", "descriptor.unique_ids",
                    "the id 'org.adaptive-grasp.test.broken-duplicate-ids' appears twice", ""},
        Expectation{"default_outside_schema", "descriptor.config_schema",
                    "/properties/weight: the default does not satisfy the schema", "lifecycle.create_destroy"},
        Expectation{"creates_any_id", "lifecycle.unknown_id", "did not refuse an unknown id", ""},
        Expectation{"accepts_wrong_type", "config.refuses_malformed",
                    "accepted a wrong-typed 'weight' (\"not a number\")", ""},
        Expectation{"fails_valid_config", "config.fuzz", "failed with internal error: unexpected exception", ""},
        Expectation{"position_dependent", "kind.robustness", "depends on its position in the batch", ""},
        Expectation{"not_reentrant", "kind.thread_safety", "concurrent calls gave other results than one call alone",
                    ""}),
    [](const auto& info) { return info.param.plugin; });

// Counted, not timed: the checks that depend on the hanging one are skipped without running.
TEST(Conformance, AHangCostsOneTimeoutNotOnePerCheck) {
    const json report = run_conformance(harness::broken_plugin("hang_in_create"), {"--timeout", "2"});
    std::size_t timeouts = 0;
    for (const json& c : report.at("checks"))
        timeouts += c.at("detail").get<std::string>().find("timed out") != std::string::npos;
    EXPECT_EQ(timeouts, 1u) << report.dump(2);
    EXPECT_EQ(outcome(report, "kind.contract"), "skip");
    EXPECT_EQ(outcome(report, "lifecycle.no_leak"), "skip");
}

// Each check in a child gets a scratch folder its runner removes: one that crashed or hung left its folder in /tmp
// (117 of them on this machine after a day of test runs).
TEST(Conformance, ACheckThatCrashesOrHangsLeavesNoScratchFolderBehind) {
    const harness::TemporaryFolder temporary;
    for (const char* plugin : {"crash_in_entry", "hang_in_create"}) {
        const ProcessResult result =
            harness::run_grasp({"conformance", "--timeout", "2", harness::broken_plugin(plugin).string()},
                               {{"TMPDIR", temporary.path().string()}});
        EXPECT_EQ(result.exit_code, 1) << plugin << ": " << result.standard_output << result.standard_error;
    }
    std::vector<std::string> left;
    for (const auto& entry : std::filesystem::directory_iterator(temporary.path()))
        left.push_back(entry.path().filename().string());
    EXPECT_TRUE(left.empty()) << "left behind: " << testing::PrintToString(left);
}

TEST(Conformance, EveryBuiltinPluginPasses) {
    std::size_t checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator(harness::build_dir() / "lib" / "grasp" / "plugins")) {
        if (entry.path().extension() != ".so") continue;
        // The checks' timeout is there to catch hangs; under the sanitizers a viewer's page of 50 000 candidates
        // takes 6 s where it takes 0.3 s.
        const json report = run_conformance(entry.path(), {"--timeout", sanitized ? "60" : "10"});
        EXPECT_TRUE(report.at("passed")) << report.dump(2);
        ++checked;
    }
    EXPECT_GE(checked, 7u);
}

TEST(Conformance, SeveralFilesGiveAnArrayAndAJunitReport) {
    harness::TemporaryFolder folder;
    const auto junit = folder.path() / "report.xml";
    const ProcessResult result = harness::run_grasp({"conformance", "--json", "--junit", junit.string(),
                                                     harness::builtin_plugin("grasp_scoring_euclidean").string(),
                                                     harness::broken_plugin("null_entry").string()});
    EXPECT_EQ(result.exit_code, 1);
    const json reports = json::parse(result.standard_output);
    ASSERT_TRUE(reports.is_array());
    ASSERT_EQ(reports.size(), 2u);
    EXPECT_TRUE(reports[0].at("passed"));
    EXPECT_FALSE(reports[1].at("passed"));
    std::ifstream stream(junit);
    std::stringstream xml;
    xml << stream.rdbuf();
    EXPECT_NE(xml.str().find("<testsuites"), std::string::npos);
    EXPECT_NE(xml.str().find("<failure message=\"grasp_plugin_entry() returned NULL"), std::string::npos) << xml.str();
    EXPECT_NE(xml.str().find("<skipped"), std::string::npos);
}

TEST(Conformance, InProcessModeRunsTheSameChecks) {
    const json report =
        run_conformance(harness::builtin_plugin("grasp_postprocessing_tcp_angle_twin"), {"--in-process"});
    EXPECT_TRUE(report.at("passed")) << report.dump(2);
    EXPECT_EQ(report.at("checks").size(), 16u);
}

TEST(Conformance, UsageErrorsExitWithTwo) {
    EXPECT_EQ(harness::run_grasp({"conformance"}).exit_code, 2);
    EXPECT_EQ(harness::run_grasp({"conformance", "/no/such/plugin.so"}).exit_code, 2);
    EXPECT_EQ(harness::run_grasp(
                  {"conformance", "--timeout", "-1", harness::builtin_plugin("grasp_scoring_euclidean").string()})
                  .exit_code,
              2);
    const ProcessResult text = harness::run_grasp({"conformance", harness::broken_plugin("future_abi").string()});
    EXPECT_EQ(text.exit_code, 1);
    EXPECT_NE(text.standard_output.find("FAIL  entry.version"), std::string::npos) << text.standard_output;
}

}  // namespace
