// `grasp synth` on the shipped job: a dataset that validates, the same seed giving the same file and another seed
// another one, the JSON summary; and bad jobs answered with file, line and key.
#include "plugin_harness.hpp"

#include <grasp/dataset/io.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace grasp;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path shipped_job = harness::source_dir() / "configs" / "synthesis" / "support_bracket_surface_sampler.yaml";

std::string read(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(Synth, TheShippedJobWritesADatasetThatValidatesAndIsReproducible) {
    harness::TemporaryFolder folder;
    const auto first = folder.path() / "first.yaml", again = folder.path() / "again.yaml", other = folder.path() / "other.yaml";
    const ProcessResult run = harness::run_grasp({"synth", shipped_job.string(), "--output", first.string()});
    ASSERT_EQ(run.exit_code, 0) << run.standard_error;
    EXPECT_NE(run.standard_output.find("400 candidates from surface_sampler"), std::string::npos) << run.standard_output;
    EXPECT_EQ(harness::run_grasp({"dataset", "validate", first.string()}).exit_code, 0);
    EXPECT_EQ(dataset::load_dataset(first).candidates.size(), 400u);
    ASSERT_EQ(harness::run_grasp({"synth", shipped_job.string(), "--output", again.string()}).exit_code, 0);
    EXPECT_EQ(read(first), read(again)) << "the same seed gives the same dataset";
    const ProcessResult seeded = harness::run_grasp({"synth", shipped_job.string(), "--output", other.string(), "--seed", "2", "--json"});
    ASSERT_EQ(seeded.exit_code, 0) << seeded.standard_error;
    EXPECT_NE(read(first), read(other));
    const json summary = json::parse(seeded.standard_output);
    EXPECT_EQ(summary.at("candidates"), 400);
    EXPECT_EQ(summary.at("seed"), 2);
    EXPECT_EQ(summary.at("plugin"), "surface_sampler");
}

TEST(Synth, BadJobsNameFileLineAndKey) {
    harness::TemporaryFolder folder;
    const auto job = folder.path() / "job.yaml";
    write(job, "plugin: no_such_sampler\nmesh: scenes/support_bracket_table/support_bracket.stl\n");
    ProcessResult r = harness::run_grasp({"synth", job.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.standard_error.find(job.string() + ":1:9: error: plugin: no synthesis plugin is called 'no_such_sampler'"),
              std::string::npos) << r.standard_error;
    write(job, "plugin: surface_sampler\nconfig: {turns: 0}\nmesh: missing.stl\nmax_candidates: -3\ncolour: red\n");
    r = harness::run_grasp({"synth", job.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.standard_error.find("config/turns"), std::string::npos) << r.standard_error;
    EXPECT_NE(r.standard_error.find(":3:7: error: mesh: no such file"), std::string::npos) << r.standard_error;
    EXPECT_NE(r.standard_error.find(":4:17: error: max_candidates"), std::string::npos) << r.standard_error;
    EXPECT_NE(r.standard_error.find(":5:1: error: colour: is not a synthesis key"), std::string::npos) << r.standard_error;
    EXPECT_FALSE(fs::exists(folder.path() / "job.dataset.yaml")) << "nothing is written for a bad job";
}

}  // namespace
