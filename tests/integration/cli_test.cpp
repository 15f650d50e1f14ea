// The `grasp` command line: plugin listing and info, dataset validate / format / info, exit codes.
#include <grasp/dataset/io.hpp>
#include <grasp/util/child_process.hpp>
#include <grasp/web/http_client.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace grasp;
using nlohmann::json;

namespace {

std::filesystem::path data(const std::string& name) { return harness::source_dir() / "tests" / "data" / name; }

std::string slurp(const std::filesystem::path& file) {
    std::ifstream stream(file, std::ios::binary);
    std::stringstream text;
    text << stream.rdbuf();
    return text.str();
}

TEST(PluginsList, ListsBuiltinsWithoutAnyEnvironment) {
    const ProcessResult result = harness::run_grasp({"plugins", "list", "--json"});
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    const json out = json::parse(result.standard_output);
    std::set<std::string> kinds;
    for (const json& plugin : out.at("plugins")) {
        kinds.insert(plugin.at("kind").get<std::string>());
        for (const char* field : {"id", "name", "version", "kind", "abi", "path"})
            EXPECT_TRUE(plugin.contains(field)) << field;
        EXPECT_EQ(plugin.at("abi"), "1.0.0");
    }
    EXPECT_EQ(kinds, (std::set<std::string>{"localisation", "synthesis", "postprocessing", "scoring"}));
    EXPECT_TRUE(out.at("errors").empty());
}

TEST(PluginsList, BrokenLibrariesOnThePluginPathAreReportedAndListingGoesOn) {
    const ProcessResult result = harness::run_grasp({"plugins", "list", "--json", "--timeout", "3"},
                                                    {{"GRASP_PLUGIN_PATH", harness::broken_plugin_dir().string()}});
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    const json out = json::parse(result.standard_output);
    std::map<std::string, std::string> errors;
    for (const json& error : out.at("errors")) {
        errors[std::filesystem::path(error.at("path").get<std::string>()).filename()] = error.at("error");
    }
    EXPECT_NE(errors["broken_crash_in_entry.so"].find("probe"), std::string::npos);
    EXPECT_NE(errors["broken_abort_at_load.so"].find("probe"), std::string::npos);
    EXPECT_NE(errors["broken_hang_at_load.so"].find("probe timed out after 3 s"), std::string::npos)
        << errors["broken_hang_at_load.so"];
    EXPECT_NE(errors["broken_null_entry.so"].find("returned NULL"), std::string::npos);
    EXPECT_NE(errors["broken_future_abi.so"].find("1.99.0"), std::string::npos);
    EXPECT_NE(errors["broken_missing_symbol.so"].find("undefined symbol"), std::string::npos);
    bool found_builtin = false;
    for (const json& plugin : out.at("plugins")) found_builtin |= plugin.at("name") == "euclidean";
    EXPECT_TRUE(found_builtin);
}

TEST(PluginsInfo, DescribesAPluginByNameOrId) {
    const ProcessResult by_name = harness::run_grasp({"plugins", "info", "TCP_ANGLE_TWIN", "--json"});
    ASSERT_EQ(by_name.exit_code, 0);
    const json info = json::parse(by_name.standard_output);
    EXPECT_EQ(info.at("id"), "org.adaptive-grasp.postprocessing.tcp-angle-twin");
    EXPECT_EQ(info.at("config_schema").at("properties").at("Rz").at("default"), 180);
    const ProcessResult text = harness::run_grasp({"plugins", "info", "org.adaptive-grasp.scoring.euclidean"});
    EXPECT_NE(text.standard_output.find("thread-safe, deterministic"), std::string::npos);
    const ProcessResult missing = harness::run_grasp({"plugins", "info", "no_such_plugin"});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.standard_error.find("no_such_plugin"), std::string::npos);
}

TEST(DatasetValidate, AValidFilePasses) {
    const ProcessResult result = harness::run_grasp({"dataset", "validate", data("thesis_snippet_4_1.yaml").string()});
    EXPECT_EQ(result.exit_code, 0) << result.standard_error;
    EXPECT_NE(result.standard_output.find("valid (2 candidates)"), std::string::npos);
}

TEST(DatasetValidate, ErrorsCarryFileLineAndKeyAndTheExitCodeIsOne) {
    const auto bad = data("invalid_dataset.yaml").string();
    const ProcessResult result =
        harness::run_grasp({"dataset", "validate", data("thesis_snippet_4_1.yaml").string(), bad});
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_NE(result.standard_error.find(bad + ":5:44: error: candidate_0/orientation/w: expected a finite number"),
              std::string::npos)
        << result.standard_error;
    EXPECT_NE(result.standard_error.find(bad + ":11:1: error: candidate_0: duplicate key (first defined at line 1)"),
              std::string::npos)
        << result.standard_error;
    const ProcessResult json_result = harness::run_grasp({"dataset", "validate", "--json", bad});
    const json report = json::parse(json_result.standard_output);
    EXPECT_FALSE(report[0].at("valid"));
    bool has_line = false;
    for (const json& d : report[0].at("diagnostics"))
        has_line |= d.at("line") == 5 && d.at("key") == "candidate_0/orientation/w";
    EXPECT_TRUE(has_line) << report.dump(2);
}

TEST(DatasetValidate, RegistryLayoutsAreChecked) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "short.yaml";
    std::ofstream(file)
        << "candidate_0:\n  method: {type: 1}\n  gripper: {type: 1, parameters: [125, 0.085], DOFs: []}\n"
           "  position: {x: 0, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n";
    const ProcessResult result = harness::run_grasp({"dataset", "validate", file.string()});
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_NE(result.standard_error.find(":1:1: error: candidate_0/gripper/parameters: gripper type 1"),
              std::string::npos)
        << result.standard_error;
    const auto registry = folder.path() / "registry.yaml";
    std::ofstream(registry) << "gripper_types:\n  1: {name: tiny, parameters: [{name: force}, {name: speed}]}\n";
    EXPECT_EQ(harness::run_grasp({"--registry", registry.string(), "dataset", "validate", file.string()}).exit_code, 0);
}

TEST(DatasetFormat, RewritesCanonicallyWithEveryValueUnchanged) {
    harness::TemporaryFolder folder;
    const auto once = folder.path() / "once.yaml";
    const auto twice = folder.path() / "twice.yaml";
    ASSERT_EQ(harness::run_grasp({"dataset", "format", data("thesis_snippet_4_1.yaml").string(), "-o", once.string()})
                  .exit_code,
              0);
    ASSERT_EQ(harness::run_grasp({"dataset", "format", once.string(), "-o", twice.string()}).exit_code, 0);
    EXPECT_EQ(slurp(once), slurp(twice)) << "canonical form is a fixed point";
    const auto original = dataset::load_dataset(data("thesis_snippet_4_1.yaml"));
    const auto formatted = dataset::load_dataset(once);
    EXPECT_EQ(dataset::format_dataset(original), dataset::format_dataset(formatted));
    // Whole numbers carry a dot, so that YAML 1.1 readers (PyYAML) read floats too.
    EXPECT_NE(slurp(once).find("    parameters: [125.0, 0.085, 0.14, 0.11, 0.14, 3.0, 70.65, 0.028, 0.0016]"),
              std::string::npos);
    EXPECT_NE(slurp(once).find("  parent_frame_id: \"picking_box_center\""), std::string::npos);
}

TEST(DatasetFormat, AnInvalidInputWritesNothing) {
    harness::TemporaryFolder folder;
    const auto out = folder.path() / "out.yaml";
    const ProcessResult result =
        harness::run_grasp({"dataset", "format", data("invalid_dataset.yaml").string(), "-o", out.string()});
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_NE(result.standard_error.find("invalid_dataset.yaml:5:44"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(DatasetInfo, CountsTypesAndBoundsPositions) {
    const ProcessResult result =
        harness::run_grasp({"dataset", "info", "--json", data("thesis_snippet_4_1.yaml").string()});
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    const json info = json::parse(result.standard_output);
    EXPECT_EQ(info.at("candidates"), 2);
    EXPECT_EQ(info.at("method_types").size(), 2u);
    EXPECT_EQ(info.at("method_types")[1].at("name"), "mimic");
    EXPECT_EQ(info.at("gripper_types")[0].at("count"), 2);
    EXPECT_EQ(info.at("parent_frames").at("picking_box_center"), 1);
    EXPECT_EQ(info.at("bounding_box").at("min")[2], 0.0118393);
    EXPECT_EQ(info.at("bounding_box").at("max")[2], 0.133);
}

TEST(DatasetValidate, ManyFindingsAreSummarisedAfterALimit) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "broken.yaml";
    {
        std::ofstream out(file);
        for (int i = 0; i < 500; ++i) out << "candidate_" << i << ": {}\n";
    }
    const ProcessResult result = harness::run_grasp({"dataset", "validate", file.string()});
    EXPECT_EQ(result.exit_code, 1);
    const auto lines = std::count(result.standard_error.begin(), result.standard_error.end(), '\n');
    EXPECT_EQ(lines, 101) << "100 findings and the summary";
    EXPECT_NE(result.standard_error.find("... and 1900 more findings (--max-findings 0 prints them all)"),
              std::string::npos)
        << result.standard_error.substr(result.standard_error.size() - 300);
    const ProcessResult all = harness::run_grasp({"dataset", "validate", "--max-findings", "0", file.string()});
    EXPECT_EQ(std::count(all.standard_error.begin(), all.standard_error.end(), '\n'), 2000);
}

// A frame name that is not UTF-8 (a file saved as Latin-1) would be written back with U+FFFD in its place, and no
// longer name its frame: refused where it is, with what to do.
TEST(DatasetInfo, TextThatIsNotUtf8IsRefusedWhereItIs) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "latin1.yaml";
    std::string text = slurp(data("thesis_snippet_4_1.yaml"));
    const std::size_t at = text.find("picking_box_center");
    text.replace(at, 18,
                 "caja_peque\xf1"
                 "a");
    std::ofstream(file) << text;
    const std::string before = text.substr(0, at + 10);
    const std::string where = ":" + std::to_string(std::count(before.begin(), before.end(), '\n') + 1) + ":" +
                              std::to_string(before.size() - before.rfind('\n')) + ": ";
    const ProcessResult result = harness::run_grasp({"dataset", "info", "--json", file.string()});
    EXPECT_EQ(result.exit_code, 1) << result.standard_output;
    EXPECT_NE(
        result.standard_error.find(file.string() + where + "error: not valid UTF-8 text (save the file as UTF-8)"),
        std::string::npos)
        << result.standard_error << "\nexpected at " << where;
}

TEST(Cli, UnknownWordsAreNamedAndRangeErrorsAreShort) {
    const ProcessResult unknown = harness::run_grasp({"frobnicate"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.standard_error.find("frobnicate"), std::string::npos) << unknown.standard_error;
    const ProcessResult negative =
        harness::run_grasp({"select", "--cascade", data("thesis_snippet_4_1.yaml").string(), "--dataset",
                            data("thesis_snippet_4_1.yaml").string(), "--object-pose", "0 0 0 0 0 0 1", "--tcp-pose",
                            "0 0 0 0 0 0 1", "--approach-distance", "-1"});
    EXPECT_EQ(negative.exit_code, 2);
    EXPECT_NE(negative.standard_error.find("'-1' is not a non-negative number"), std::string::npos)
        << negative.standard_error;
    EXPECT_LT(negative.standard_error.size(), 300u) << "no 309-digit DBL_MAX: " << negative.standard_error;
}

// Every numeric option, each with values CLI11 itself would let through or explain in 309 digits: a NaN, an
// infinity, a negative count wrapped to 2^64 - 1, a count past its type saturated to the largest.
TEST(Cli, EveryNumericOptionRefusesWhatItCannotMeanInAShortMessage) {
    const std::string file = data("thesis_snippet_4_1.yaml").string();
    const std::vector<std::string> select{"select",        "--cascade",     file,         "--dataset",    file,
                                          "--object-pose", "0 0 0 0 0 0 1", "--tcp-pose", "0 0 0 0 0 0 1"};
    const std::vector<std::string> synth{"synth", file};
    const std::vector<std::string> list{"plugins", "list"};
    const std::vector<std::string> conformance{"conformance", file};
    const std::vector<std::string> validate{"dataset", "validate", file};
    struct Case {
        std::vector<std::string> command;
        std::string option;
        std::vector<std::string> values;
    };
    const std::vector<Case> cases{
        {select, "--model-scale", {"nan", "inf", "0", "-1", "1e400"}},
        {select, "--top", {"0", "-1", "1.5", "99999999999999999999999"}},
        {select, "--approach-distance", {"nan", "-inf", "-1"}},
        {select, "--threads", {"0", "65", "-1"}},
        {list, "--timeout", {"nan", "0", "-2", "inf"}},
        {conformance, "--timeout", {"nan", "0"}},
        {validate, "--max-findings", {"-1", "1e99", "99999999999999999999"}},
        {synth, "--seed", {"-1", "9223372036854775808", "18446744073709551616", "99999999999999999999", "0x10", "1e3"}},
    };
    for (const Case& c : cases) {
        for (const std::string& value : c.values) {
            std::vector<std::string> arguments = c.command;
            arguments.insert(arguments.end(), {c.option, value});
            const ProcessResult result = harness::run_grasp(arguments);
            const std::string said = c.option + " " + value + ": " + result.standard_error;
            EXPECT_EQ(result.exit_code, 2) << said;
            EXPECT_NE(result.standard_error.find(c.option), std::string::npos) << said;
            EXPECT_NE(result.standard_error.find("'" + value + "'"), std::string::npos) << said;
            EXPECT_LT(result.standard_error.size(), 200u) << said;
        }
    }
    const ProcessResult largest_seed = harness::run_grasp({"synth", file, "--seed", "9223372036854775807"});
    EXPECT_EQ(largest_seed.standard_error.find("--seed"), std::string::npos) << largest_seed.standard_error;
}

TEST(Cli, TheOtherProgramsUsageErrorsExitWithTwoToo) {
    for (const std::vector<std::string>& usage :
         std::vector<std::vector<std::string>>{{"tracker-sim", "--seed", "-1"},
                                               {"tracker-sim", "--port", "70000"},
                                               {"tracker-sim", "--noise-mm", "nan"},
                                               {"tracker-sim", "--frobnicate"},
                                               {"grasp-demo", "--frobnicate"}}) {
        std::vector<std::string> argv = usage;
        argv[0] = harness::program(usage[0]).string();
        const ProcessResult result = run_process(argv);
        EXPECT_EQ(result.exit_code, 2) << usage[0] << " " << usage[1] << ": " << result.standard_error;
        EXPECT_LT(result.standard_error.size(), 200u) << result.standard_error;
    }
}

TEST(Cli, UsageErrorsExitWithTwoAndHelpWithZero) {
    EXPECT_EQ(harness::run_grasp({}).exit_code, 2);
    EXPECT_EQ(harness::run_grasp({"frobnicate"}).exit_code, 2);
    EXPECT_EQ(harness::run_grasp({"dataset", "validate"}).exit_code, 2);
    EXPECT_EQ(harness::run_grasp({"--log-level", "loud", "plugins", "list"}).exit_code, 2);
    for (const std::vector<std::string>& help : std::vector<std::vector<std::string>>{
             {"--help"}, {"plugins", "list", "--help"}, {"conformance", "--help"}, {"dataset", "format", "--help"}}) {
        const ProcessResult result = harness::run_grasp(help);
        EXPECT_EQ(result.exit_code, 0);
        EXPECT_NE(result.standard_output.find("Usage"), std::string::npos);
    }
}

// grasp view routes by the viewer's own table (web::ViewerEndpoints::endpoints()) and GET /status, as graspd does:
// a path it serves with another method is a 405 naming GET, anything else a 404.
TEST(View, ServesTheViewerEndpointsAndRoutesTheRestLikeGraspd) {
    ChildProcess view(
        {(harness::build_dir() / "bin" / "grasp").string(), "view",
         (harness::source_dir() / "examples" / "postprocess" / "support_bracket" / "file_1.yaml").string()});
    const std::optional<std::string> line = view.wait_for_line("grasp view: ", std::chrono::seconds(20));
    ASSERT_TRUE(line) << "no URL printed";
    const std::size_t colon = line->find("127.0.0.1:");
    ASSERT_NE(colon, std::string::npos) << *line;
    const auto port = static_cast<unsigned short>(std::stoi(line->substr(colon + 10)));
    const web::HttpReply status = web::http_call(port, "GET", "/status");
    EXPECT_EQ(status.status, 200u);
    EXPECT_EQ(status.body["datasets"], json::array({"file_1"}));
    EXPECT_EQ(web::http_call(port, "GET", "/datasets/file_1").body["candidates"].size(), 14u);
    const web::HttpReply posted = web::http_call(port, "POST", "/scene", "{}");
    EXPECT_EQ(posted.status, 405u);
    EXPECT_EQ(posted.body["error"], "/scene takes GET, not POST") << posted.body.dump();
    EXPECT_EQ(web::http_call(port, "GET", "/select").status, 404u);
    EXPECT_EQ(web::http_call(port, "GET", "/datasets/file_1/more").status, 404u);
    view.stop();
}

}  // namespace
