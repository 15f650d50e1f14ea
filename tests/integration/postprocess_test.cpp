// `grasp postprocess` on the shipped pipelines: the thesis' Snippet 4.5 as written, the JSON summary, dry runs,
// and bad configs answered with file, line and key.
#include <grasp/dataset/io.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace grasp;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path example(const std::string& name) { return harness::source_dir() / "examples" / "postprocess" / name; }

TEST(Postprocess, TheThesisSnippetRunsAndPrintsItsSteps) {
    harness::TemporaryFolder folder;
    const auto out = folder.path() / "out.yaml";
    const ProcessResult result =
        harness::run_grasp({"postprocess", example("snippet_4_5.yaml").string(), "-o", out.string()});
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    EXPECT_NE(result.standard_output.find("LOAD_CANDIDATES"), std::string::npos);
    EXPECT_NE(result.standard_output.find("candidates written to " + out.string()), std::string::npos);
    EXPECT_NE(result.standard_error.find("[debug]"), std::string::npos)
        << "ros_verbosity_level: 'DEBUG' is the log level";
    EXPECT_GT(dataset::load_dataset(out).candidates.size(), 0u);
}

TEST(Postprocess, JsonSummaryAndLogFile) {
    harness::TemporaryFolder folder;
    const auto out = folder.path() / "out.yaml";
    const auto log = folder.path() / "run.log";
    const ProcessResult result = harness::run_grasp(
        {"postprocess", example("two_operators.yaml").string(), "-o", out.string(), "--log", log.string(), "--json"});
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    const json summary = json::parse(result.standard_output);
    ASSERT_EQ(summary.at("steps").size(), 5u);
    EXPECT_EQ(summary.at("steps")[0].at("method"), "LOAD_CANDIDATES");
    EXPECT_EQ(summary.at("steps")[0].at("out"), 34);
    EXPECT_EQ(summary.at("steps")[3].at("method"), "OBJ_ANGLE_TWIN")
        << "order 40 runs before 50, whatever the file order";
    EXPECT_EQ(summary.at("candidates"), summary.at("steps")[4].at("out"));
    std::ifstream stream(log);
    const std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("loaded 14 candidates"), std::string::npos) << text;
    EXPECT_NE(text.find("OBJ_ANGLE_TWIN"), std::string::npos);
}

TEST(Postprocess, ADryRunWritesNothing) {
    harness::TemporaryFolder folder;
    const auto out = folder.path() / "out.yaml";
    const ProcessResult result =
        harness::run_grasp({"postprocess", example("two_operators.yaml").string(), "-o", out.string(), "--dry-run"});
    EXPECT_EQ(result.exit_code, 0) << result.standard_error;
    EXPECT_NE(result.standard_output.find("nothing was written"), std::string::npos);
    EXPECT_FALSE(fs::exists(out));
}

TEST(Postprocess, BadConfigsExitWithOneAndNameFileLineAndKey) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "bad.yaml";
    std::ofstream(file) << "pipeline:\n  0_LOAD_CANDIDATES: {model_file_name: x}\n  1_DISTANCE_FILTER:\n"
                           "    abs_euclidean_distance_threshold: near\n";
    const ProcessResult result = harness::run_grasp({"postprocess", file.string()});
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_NE(result.standard_error.find(
                  file.string() +
                  ":4:39: error: pipeline/1_DISTANCE_FILTER/abs_euclidean_distance_threshold: expected number"),
              std::string::npos)
        << result.standard_error;
    const ProcessResult missing_data = harness::run_grasp({"postprocess", example("snippet_4_5.yaml").string(), "-o",
                                                           (folder.path() / "no" / "dir" / "x.yaml").string()});
    EXPECT_EQ(missing_data.exit_code, 1);
    EXPECT_EQ(harness::run_grasp({"postprocess"}).exit_code, 2);
    EXPECT_EQ(harness::run_grasp({"postprocess", "/no/such/pipeline.yaml"}).exit_code, 2);
}

}  // namespace
