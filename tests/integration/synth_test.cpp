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
    const auto first = folder.path() / "first.yaml", again = folder.path() / "again.yaml",
               other = folder.path() / "other.yaml";
    const ProcessResult run = harness::run_grasp({"synth", shipped_job.string(), "--output", first.string()});
    ASSERT_EQ(run.exit_code, 0) << run.standard_error;
    EXPECT_NE(run.standard_output.find("400 candidates from surface_sampler"), std::string::npos)
        << run.standard_output;
    EXPECT_EQ(harness::run_grasp({"dataset", "validate", first.string()}).exit_code, 0);
    EXPECT_EQ(dataset::load_dataset(first).candidates.size(), 400u);
    ASSERT_EQ(harness::run_grasp({"synth", shipped_job.string(), "--output", again.string()}).exit_code, 0);
    EXPECT_EQ(read(first), read(again)) << "the same seed gives the same dataset";
    const ProcessResult seeded =
        harness::run_grasp({"synth", shipped_job.string(), "--output", other.string(), "--seed", "2", "--json"});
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
    EXPECT_NE(
        r.standard_error.find(job.string() + ":1:9: error: plugin: no synthesis plugin is called 'no_such_sampler'"),
        std::string::npos)
        << r.standard_error;
    write(job, "plugin: surface_sampler\nconfig: {turns: 0}\nmesh: missing.stl\nmax_candidates: -3\ncolour: red\n");
    r = harness::run_grasp({"synth", job.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.standard_error.find("config/turns"), std::string::npos) << r.standard_error;
    EXPECT_NE(r.standard_error.find(":3:7: error: mesh: no such file"), std::string::npos) << r.standard_error;
    EXPECT_NE(r.standard_error.find(":4:17: error: max_candidates"), std::string::npos) << r.standard_error;
    EXPECT_NE(r.standard_error.find(":5:1: error: colour: unknown key (known keys: plugin, "), std::string::npos)
        << r.standard_error;
    EXPECT_FALSE(fs::exists(folder.path() / "job.dataset.yaml")) << "nothing is written for a bad job";
}

TEST(Synth, AnUnboundedCandidateCountIsRefusedBeforeAnythingRuns) {
    harness::TemporaryFolder folder;
    const auto job = folder.path() / "job.yaml";
    write(job,
          "plugin: surface_sampler\nmesh: scenes/support_bracket_table/support_bracket.stl\n"
          "max_candidates: 99999999999\n");
    const ProcessResult r = harness::run_grasp({"synth", job.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.standard_error.find(":3:17: error: max_candidates: must be from 1 to 10000000 (every candidate"),
              std::string::npos)
        << r.standard_error;
}

// Numbers that are no numbers here, or out of any sensible range, are named for what they are.
TEST(Synth, NonFiniteHugeAndNegativeNumbersAreRefusedForWhatTheyAre) {
    harness::TemporaryFolder folder;
    const auto job = folder.path() / "job.yaml";
    write(job,
          "plugin: surface_sampler\nmesh: scenes/support_bracket_table/support_bracket.stl\nmesh_scale: 1e300\n"
          "min_quality: .nan\nseed: 1e23\n");
    const ProcessResult r = harness::run_grasp({"synth", job.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.standard_error.find(":3:13: error: mesh_scale: must be from 0.000001 to 1000"), std::string::npos)
        << r.standard_error;
    EXPECT_NE(r.standard_error.find(":4:14: error: min_quality: expected a finite number, not .nan"), std::string::npos)
        << r.standard_error;
    EXPECT_NE(
        r.standard_error.find(":5:7: error: seed: expected a whole number, not 1e23 (beyond 9223372036854775807)"),
        std::string::npos)
        << r.standard_error;
    write(job, "plugin: surface_sampler\nmesh: scenes/support_bracket_table/support_bracket.stl\n");
    const ProcessResult negative = harness::run_grasp({"synth", job.string(), "--seed", "-1"});
    EXPECT_EQ(negative.exit_code, 2) << "not wrapped to 2^64 - 1";
    EXPECT_NE(negative.standard_error.find("'-1' is not a whole number from 0 to 9223372036854775807"),
              std::string::npos)
        << negative.standard_error;
    // A scale so small the part's area underflows is the job's error, not the plugin's "no surface area".
    write(job, "plugin: surface_sampler\nmesh: scenes/support_bracket_table/support_bracket.stl\nmesh_scale: 1e-300\n");
    const ProcessResult tiny = harness::run_grasp({"synth", job.string()});
    EXPECT_EQ(tiny.exit_code, 1) << tiny.standard_error;
    EXPECT_NE(tiny.standard_error.find(":3:13: error: mesh_scale: must be from 0.000001 to 1000"), std::string::npos)
        << tiny.standard_error;
}

// A file the job names but that is not there is said once, at the job's line.
TEST(Synth, AMissingGripperFileIsNamedOnceAtItsLine) {
    harness::TemporaryFolder folder;
    const auto job = folder.path() / "job.yaml";
    write(job,
          "plugin: antipodal\nmesh: scenes/support_bracket_table/support_bracket.stl\ngripper: no_such_gripper.yaml\n");
    const ProcessResult r = harness::run_grasp({"synth", job.string()});
    EXPECT_EQ(r.exit_code, 1) << r.standard_error;
    EXPECT_NE(r.standard_error.find(":3:10: error: gripper: no such file: "), std::string::npos) << r.standard_error;
    EXPECT_EQ(r.standard_error.find("no such file"), r.standard_error.rfind("no such file")) << r.standard_error;
}

TEST(Synth, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
    harness::TemporaryFolder folder;
    const auto job = folder.path() / "job.yaml";
    const std::string text = "plugin: surface_sampler\nmesh: scenes/support_bracket_table/support_bracket.stl\n";
    write(job, text);
    ProcessResult r = harness::run_grasp({"synth", job.string(), "-o", job.string()});
    EXPECT_EQ(r.exit_code, 2) << r.standard_error;
    EXPECT_NE(r.standard_error.find("is the job file: writing it would overwrite it"), std::string::npos)
        << r.standard_error;
    write(job, text + "output: ./job.yaml\n");
    r = harness::run_grasp({"synth", job.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.standard_error.find(":3:9: error: output: is the job file"), std::string::npos) << r.standard_error;
    std::ifstream kept(job);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(kept)), std::istreambuf_iterator<char>()),
              text + "output: ./job.yaml\n");
}

}  // namespace

// The antipodal plugin's output is a dataset a cell can use: it validates, flows through the thesis' post-processing
// pipeline (Snippet 4.5) and `grasp select` ranks it.
TEST(Synth, AntipodalGraspsValidatePostProcessAndSelect) {
    harness::TemporaryFolder folder;
    fs::create_directories(folder.path() / "support_bracket");
    const fs::path synthesized = folder.path() / "support_bracket" / "file_0.yaml";
    const fs::path job = harness::source_dir() / "configs" / "synthesis" / "support_bracket_2f140_antipodal.yaml";
    const ProcessResult run = harness::run_grasp({"synth", job.string(), "--output", synthesized.string(), "--json"});
    ASSERT_EQ(run.exit_code, 0) << run.standard_error;
    const json summary = json::parse(run.standard_output);
    EXPECT_EQ(summary.at("candidates"), 300);
    EXPECT_GT(summary.at("quality").at("min").get<double>(), 0.0) << "every grasp is in force closure";
    EXPECT_LE(summary.at("quality").at("min").get<double>(), summary.at("quality").at("median").get<double>());
    const ProcessResult validated = harness::run_grasp({"dataset", "validate", synthesized.string()});
    EXPECT_EQ(validated.exit_code, 0) << validated.standard_output << validated.standard_error;

    fs::copy_file(harness::source_dir() / "examples" / "postprocess" / "snippet_4_5.yaml",
                  folder.path() / "pipeline.yaml");
    const fs::path processed = folder.path() / "processed.yaml";
    const ProcessResult pipeline =
        harness::run_grasp({"postprocess", (folder.path() / "pipeline.yaml").string(), "-o", processed.string()});
    ASSERT_EQ(pipeline.exit_code, 0) << pipeline.standard_error;
    const auto kept = dataset::load_dataset(processed).candidates.size();
    EXPECT_GT(kept, 0u);

    const ProcessResult selected = harness::run_grasp(
        {"select", "--cascade", (harness::source_dir() / "examples/selection/geometric_cascade.yaml").string(),
         "--dataset", processed.string(), "--object-pose", "0.5 0 0.02 0 0 0 1", "--tcp-pose", "0.4 0.1 0.4 1 0 0 0",
         "--frame", "picking_box_center=0.5 0 0 0 0 0 1", "--json"});
    ASSERT_EQ(selected.exit_code, 0) << selected.standard_error;
    const json answer = json::parse(selected.standard_output);
    std::size_t discarded = 0;
    for (const auto& [stage, count] : answer.at("discarded").items()) discarded += count.get<std::size_t>();
    EXPECT_EQ(discarded + answer.at("ranking").size(), kept) << "every post-processed grasp was ranked or discarded";
    EXPECT_TRUE(answer.at("feasible")) << selected.standard_output;
}

// Every shipped job runs and writes a dataset that validates, with candidates graded by their plugin.
TEST(Synth, EveryShippedJobMakesAValidDataset) {
    harness::TemporaryFolder folder;
    int jobs = 0;
    for (const auto& entry : fs::directory_iterator(harness::source_dir() / "configs" / "synthesis")) {
        if (entry.path().extension() != ".yaml") continue;
        ++jobs;
        const fs::path output = folder.path() / entry.path().filename();
        const ProcessResult run =
            harness::run_grasp({"synth", entry.path().string(), "--output", output.string(), "--json"});
        ASSERT_EQ(run.exit_code, 0) << entry.path() << ": " << run.standard_error;
        const json summary = json::parse(run.standard_output);
        EXPECT_GT(summary.at("candidates").get<int>(), 0) << entry.path();
        if (summary.at("plugin") != "surface_sampler") {
            EXPECT_GT(summary.at("quality").at("min").get<double>(), 0.0) << entry.path();
        }
        const ProcessResult validated = harness::run_grasp({"dataset", "validate", output.string()});
        EXPECT_EQ(validated.exit_code, 0) << entry.path() << ": " << validated.standard_output;
    }
    EXPECT_GE(jobs, 14);
}
