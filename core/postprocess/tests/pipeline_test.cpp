#include <grasp/dataset/io.hpp>
#include <grasp/postprocess/pipeline.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace grasp;
namespace fs = std::filesystem;

namespace {

const plugins::Catalog& builtins() {
    static const plugins::Catalog catalog =
        plugins::Catalog::scan(plugins::find_plugin_files({harness::build_dir() / "lib" / "grasp" / "plugins"}),
                               std::chrono::seconds(10), harness::probe_helper());
    return catalog;
}

// A folder holding the shipped sample demonstrations and a pipeline file written by the test.
struct Workspace {
    harness::TemporaryFolder folder;
    Workspace() {
        fs::copy(harness::source_dir() / "examples" / "postprocess" / "support_bracket",
                 folder.path() / "support_bracket");
    }
    fs::path write(const std::string& text) const {
        const fs::path file = folder.path() / "pipeline.yaml";
        std::ofstream(file) << text;
        return file;
    }
};

std::vector<std::string> errors_of(const fs::path& file) {
    try {
        postprocess::load_pipeline(file, builtins());
    } catch (const InputError& e) {
        std::vector<std::string> lines;
        for (const Diagnostic& d : e.diagnostics()) lines.push_back(d.to_string());
        return lines;
    }
    return {};
}

const char* const loader = "  0_LOAD_CANDIDATES:\n    model_file_name: support_bracket\n    number_of_files: 2\n";

TEST(Pipeline, TheThesisSnippetRunsAsWritten) {
    Workspace workspace;
    fs::copy(harness::source_dir() / "examples" / "postprocess" / "snippet_4_5.yaml", workspace.folder.path());
    const auto pipeline = postprocess::load_pipeline(workspace.folder.path() / "snippet_4_5.yaml", builtins());
    EXPECT_EQ(pipeline.output_file, workspace.folder.path() / "snippet_4_5.output.yaml");
    EXPECT_FALSE(pipeline.log_file);
    EXPECT_EQ(pipeline.log_level, spdlog::level::debug);
    ASSERT_EQ(pipeline.steps.size(), 3u);
    const auto result = postprocess::run_pipeline(pipeline);
    ASSERT_TRUE(result.written);
    EXPECT_EQ(result.steps[0].out, 20u);
    EXPECT_EQ(result.steps[0].added, 20u);
    EXPECT_EQ(result.steps[1].in, 20u);
    EXPECT_GT(result.steps[1].removed, 0u) << "the sample demonstrations repeat each grasp";
    EXPECT_EQ(result.steps[2].out, 2 * result.steps[1].out);
    EXPECT_EQ(result.steps[2].added, result.steps[1].out);
    const auto written = dataset::load_dataset(pipeline.output_file);
    ASSERT_EQ(written.candidates.size(), result.steps[2].out);
    for (std::size_t i = 0; i < written.candidates.size(); ++i)
        EXPECT_EQ(written.candidates[i].id, dataset::candidate_id(i));
    EXPECT_EQ(written.candidates[0].extras.size(), 1u) << "the demonstration note survives the pipeline";
}

TEST(Pipeline, StepsRunInIntegerOrderNotFileOrder) {
    Workspace workspace;
    const auto file =
        workspace.write(std::string("pipeline:\n  10_TCP_ANGLE_TWIN: {Rz: 90}\n  9_DISTANCE_FILTER: {}\n") +
                        "  2_LOAD_CANDIDATES: {model_file_name: support_bracket}\n");
    const auto pipeline = postprocess::load_pipeline(file, builtins());
    ASSERT_EQ(pipeline.steps.size(), 3u);
    EXPECT_EQ(pipeline.steps[0].method, "LOAD_CANDIDATES");
    EXPECT_EQ(pipeline.steps[1].method, "DISTANCE_FILTER");
    EXPECT_EQ(pipeline.steps[2].method, "TCP_ANGLE_TWIN");
    EXPECT_EQ(pipeline.steps[2].config.at("Rz"), 90);
}

TEST(Pipeline, BadConfigsGetFileLineAndKey) {
    Workspace workspace;
    const auto file = workspace.write(std::string("apm_mode: maybe\nverbosity: 3\npipeline:\n") + loader +
                                      "  1_DISTANCE_FILTER:\n    abs_euclidean_distance_threshold: -0.01\n"
                                      "  2_MAGIC_FILTER: {}\n  3_TCP_ANGLE_TWIN: {Rz: 180, Rq: 3}\n  x_OOPS: {}\n"
                                      "  1_TCP_ANGLE_TWIN: {}\n");
    const auto lines = errors_of(file);
    const std::string f = file.string();
    auto has = [&](const std::string& text) {
        return std::any_of(lines.begin(), lines.end(),
                           [&](const std::string& l) { return l.find(text) != std::string::npos; });
    };
    EXPECT_TRUE(has(f + ":1:11: error: apm_mode: expected true or false")) << ::testing::PrintToString(lines);
    EXPECT_TRUE(has(f + ":2:1: error: verbosity: unknown key"));
    EXPECT_TRUE(
        has(f + ":8:39: error: pipeline/1_DISTANCE_FILTER/abs_euclidean_distance_threshold: must be at least 0"));
    EXPECT_TRUE(
        has(f + ":9:3: error: pipeline/2_MAGIC_FILTER: no post-processing plugin named 'MAGIC_FILTER' (available: "));
    EXPECT_TRUE(
        has("DISTANCE_FILTER, LOAD_CANDIDATES, OBJ_ANGLE_TWIN, TCP_ANGLE_TWIN, VIEWER, GRASPIT_VIEWER, RVIZ_VIEWER)"));
    EXPECT_TRUE(has(f + ":10:") && has("pipeline/3_TCP_ANGLE_TWIN/Rq: unknown key"));
    EXPECT_TRUE(has(f + ":11:3: error: pipeline/x_OOPS: a step is named <order>_<METHOD>"));
    EXPECT_TRUE(has(f + ":12:3: error: pipeline/1_TCP_ANGLE_TWIN: order 1 is already used by 1_DISTANCE_FILTER"));
}

TEST(Pipeline, OutputsThatWouldOverwriteTheConfigurationAreRefused) {
    Workspace workspace;
    const std::string steps = std::string("pipeline:\n") + loader;
    auto first_error = [&](const std::string& head) {
        const auto lines = errors_of(workspace.write(head + steps));
        return lines.empty() ? std::string("accepted") : lines.front();
    };
    EXPECT_NE(first_error("output_file_path: pipeline.yaml\n")
                  .find(":1:19: error: output_file_path: is the pipeline file itself"),
              std::string::npos)
        << first_error("output_file_path: pipeline.yaml\n");
    EXPECT_NE(first_error("output_log_path: ./pipeline.yaml\n").find("output_log_path: is the pipeline file itself"),
              std::string::npos);
    EXPECT_NE(first_error("output_file_path: out.yaml\noutput_log_path: out.yaml\n")
                  .find(":2:18: error: output_log_path: is the output dataset"),
              std::string::npos)
        << first_error("output_file_path: out.yaml\noutput_log_path: out.yaml\n");
}

TEST(Pipeline, TheFirstStepMustBeALoader) {
    Workspace workspace;
    const auto lines =
        errors_of(workspace.write(std::string("pipeline:\n  0_TCP_ANGLE_TWIN: {}\n") + "  1_LOAD_CANDIDATES: {}\n"));
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(lines[0].find(":2:3: error: pipeline/0_TCP_ANGLE_TWIN: the first step (lowest order) must be a loader"),
              std::string::npos)
        << lines[0];
    EXPECT_FALSE(errors_of(workspace.write("pipeline: {}\n")).empty());
}

TEST(Pipeline, AppendModeAddsAfterTheExistingOutputWithoutCollisions) {
    Workspace workspace;
    const auto file =
        workspace.write(std::string("output_file_path: out/merged.yaml\napm_mode: true\npipeline:\n") + loader);
    fs::create_directories(workspace.folder.path() / "out");
    const auto pipeline = postprocess::load_pipeline(file, builtins());
    const auto first = postprocess::run_pipeline(pipeline);
    const auto second = postprocess::run_pipeline(pipeline);
    EXPECT_EQ(first.output.candidates.size(), 34u);
    EXPECT_EQ(second.kept_from_existing, 34u);
    const auto merged = dataset::load_dataset(workspace.folder.path() / "out" / "merged.yaml");
    ASSERT_EQ(merged.candidates.size(), 68u);
    EXPECT_EQ(merged.candidates.back().id, "candidate_67");
}

TEST(Pipeline, ADryRunCreatesEveryPluginAndWritesNothing) {
    Workspace workspace;
    const auto pipeline = postprocess::load_pipeline(workspace.write(std::string("pipeline:\n") + loader), builtins());
    const auto result = postprocess::run_pipeline(pipeline, {true, {}});
    EXPECT_FALSE(result.written);
    EXPECT_FALSE(fs::exists(pipeline.output_file));
}

TEST(Pipeline, AFailingStepNamesItselfAndWritesNothing) {
    Workspace workspace;
    const auto file = workspace.write("pipeline:\n  0_LOAD_CANDIDATES: {model_file_name: no_such_part}\n");
    const auto pipeline = postprocess::load_pipeline(file, builtins());
    try {
        postprocess::run_pipeline(pipeline);
        FAIL() << "expected a PluginError";
    } catch (const plugins::PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("pipeline/0_LOAD_CANDIDATES"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no_such_part/file_0.yaml"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(pipeline.output_file));
}

}  // namespace
