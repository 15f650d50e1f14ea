#include <grasp/evaluation/evaluation_file.hpp>

#include <grasp/util/diagnostic.hpp>
#include <grasp/util/installation.hpp>

#include "strict_file_test.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using grasp::evaluation::read_evaluation_file;

class EvaluationFileTest : public StrictFileTest {
protected:
    EvaluationFileTest() : StrictFileTest("eval.yaml", [](const fs::path& file) { read_evaluation_file(file); }) {}
    void SetUp() override { std::ofstream(folder.path() / "data.yaml") << "{}\n"; }

    const std::string valid =
        "datasets: [data.yaml]\n"
        "object: {mesh: scenes/support_bracket_table/support_bracket.stl, mesh_scale: 0.1}\n"
        "gripper: grippers/robotiq_2f_85.yaml\n";
};

TEST_F(EvaluationFileTest, AShortFileTakesTheDocumentedDefaults) {
    const auto e = read_evaluation_file(write(valid));
    ASSERT_EQ(e.datasets.size(), 1u);
    EXPECT_EQ(e.datasets[0], folder.path() / "data.yaml");
    EXPECT_EQ(e.mesh.filename(), "support_bracket.stl") << "found among the shipped configs";
    EXPECT_EQ(e.gripper.filename(), "robotiq_2f_85.yaml");
    EXPECT_EQ(e.trials, 10);
    EXPECT_EQ(e.seed, 1u);
    EXPECT_TRUE(e.support);
    EXPECT_EQ(e.last_stage, grasp::evaluation::Phase::handling);
    EXPECT_DOUBLE_EQ(e.randomisation.friction_low, 0.2);
    EXPECT_DOUBLE_EQ(e.randomisation.friction_high, 1.2);
    EXPECT_DOUBLE_EQ(e.protocol.hold_s, 3.0);
}

TEST_F(EvaluationFileTest, EveryKeyIsRead) {
    const auto e =
        read_evaluation_file(write(valid + "support: none\nstages: [prediction, reaching, holding]\ntrials: 3\n"
                                           "seed: 7\nepsilon_floor: 0.001\nmax_candidates: 5\nfriction: 0.5\n"
                                           "pose_noise: {position_mm: 1, rotation_deg: 2}\n"
                                           "holding: {lift_m: 0.05, hold_s: 1, max_slip_mm: 3}\n"
                                           "handling: {rotation_deg: 10, tug_g: 2, tug_s: 0.2}\n"
                                           "approach: {distance_m: 0.05}\n"));
    EXPECT_FALSE(e.support);
    EXPECT_EQ(e.last_stage, grasp::evaluation::Phase::holding);
    EXPECT_FALSE(e.protocol.handling);
    EXPECT_TRUE(e.protocol.holding);
    EXPECT_EQ(e.trials, 3);
    EXPECT_EQ(e.seed, 7u);
    EXPECT_EQ(e.max_candidates, 5u);
    EXPECT_DOUBLE_EQ(e.randomisation.friction_low, 0.5);
    EXPECT_DOUBLE_EQ(e.randomisation.friction_high, 0.5);
    EXPECT_DOUBLE_EQ(e.randomisation.rotation_sigma_deg, 2.0);
    EXPECT_DOUBLE_EQ(e.protocol.lift_m, 0.05);
    EXPECT_DOUBLE_EQ(e.protocol.tug_g, 2.0);
    EXPECT_DOUBLE_EQ(e.protocol.approach_distance_m, 0.05);
}

// A cup feels a surface the voxels recess by up to half a voxel, so the decomposition's resolution is the file's.
TEST_F(EvaluationFileTest, TheObjectsDecompositionIsSetInItsSection) {
    std::string text = valid;
    const std::string object = "mesh_scale: 0.1}";
    text.replace(text.find(object), object.size(), "mesh_scale: 0.1, parts: 16, voxels: 80}");
    const auto e = read_evaluation_file(write(text));
    EXPECT_EQ(e.decomposition.parts, 16);
    EXPECT_EQ(e.decomposition.voxels_along_longest_side, 80);
    text.replace(text.find("voxels: 80"), 10, "voxels: 2 ");
    const std::string refused = refusal(text);
    EXPECT_NE(refused.find(":2:102: error: object/voxels: must be from 4 to 200"), std::string::npos) << refused;
}

// Every shipped evaluation reads, with its job or with a dataset in its place, and there is one for each synthesis job
// but the surface sampler's, whose candidates have no gripper to try, and one for the demo's taught grasps.
TEST_F(EvaluationFileTest, EveryShippedEvaluationReadsAndEachSynthesisJobHasOne) {
    const fs::path configs = grasp::installation::configs_dir();
    std::size_t evaluations = 0;
    for (const auto& entry : fs::directory_iterator(configs / "evaluation")) {
        SCOPED_TRACE(entry.path().string());
        EXPECT_NO_THROW(read_evaluation_file(entry.path(), {folder.path() / "data.yaml"}));
        ++evaluations;
        if (entry.path().filename() == "demo_taught_2f140.yaml") continue;  // grasp demo's dataset: taught, not made
        const auto e = read_evaluation_file(entry.path());
        ASSERT_TRUE(e.synthesis) << "runs its job, so that Offline-GPT is measured";
        EXPECT_EQ(e.synthesis->job.filename(), entry.path().filename());
    }
    for (const auto& entry : fs::directory_iterator(configs / "synthesis")) {
        const std::string job = entry.path().filename().string();
        if (job.find("surface_sampler") != std::string::npos) continue;
        EXPECT_TRUE(fs::exists(configs / "evaluation" / job)) << job << " has no evaluation";
    }
    EXPECT_EQ(evaluations, 14u) << "13 synthesis jobs and the demo's taught grasps";
}

TEST_F(EvaluationFileTest, MistakesAreNamedWithTheirLineAndKey) {
    const std::string file = (folder.path() / "eval.yaml").string();
    const std::string text = refusal(valid +
                                     "trials: 0\n"                         // 4
                                     "friction: [1.2, 0.2]\n"              // 5
                                     "stages: [holding]\n"                 // 6
                                     "holding: {hold_s: .nan, slip: 3}\n"  // 7
                                     "support: floor\n"                    // 8
                                     "seeds: 3\n");                        // 9
    for (const std::string& expected :
         {file + ":4:9: error: trials: must be from 1 to 100000",
          file + ":5:11: error: friction: expected a friction coefficient from 0.001 to 10, or [low, high]",
          file + ":6:9: error: stages: expected the first stages of [prediction, reaching, holding, handling]",
          file + ":7:19: error: holding/hold_s: expected a finite number, not .nan",
          file + ":7:25: error: holding/slip: unknown key (known keys: lift_m, hold_s, max_slip_mm)",
          file + ":8:10: error: support: expected table or none", file + ":9:1: error: seeds: unknown key"}) {
        EXPECT_NE(text.find(expected), std::string::npos) << "expected: " << expected << "\nin:\n" << text;
    }
    EXPECT_LT(text.find(":4:9:"), text.find(":9:1:")) << "in the file's order";
}

// The evaluation of a synthesis job names the job; the host runs it (its time is Offline-GPT) and sets the datasets.
TEST_F(EvaluationFileTest, ASynthesisJobStandsForTheDatasets) {
    const std::string rest = valid.substr(valid.find('\n') + 1);
    const auto e = read_evaluation_file(write("synthesis: synthesis/rod_2f85_antipodal.yaml\n" + rest));
    ASSERT_TRUE(e.synthesis);
    EXPECT_EQ(e.synthesis->job.filename(), "rod_2f85_antipodal.yaml") << "found among the shipped configs";
    EXPECT_EQ(e.synthesis->named_at.line, 1);
    EXPECT_TRUE(e.datasets.empty()) << "the job makes them";

    const auto instead =
        read_evaluation_file(write("synthesis: synthesis/rod_2f85_antipodal.yaml\n" + rest), {"made.yaml"});
    EXPECT_FALSE(instead.synthesis) << "a dataset given in its place is judged instead, without running the job";
    EXPECT_EQ(instead.datasets, std::vector<fs::path>{"made.yaml"});
    EXPECT_NO_THROW(read_evaluation_file(write("synthesis: nowhere.yaml\n" + rest), {"made.yaml"}))
        << "as the file's datasets need not exist when others are judged, nor need its job";

    const std::string both = refusal(valid + "synthesis: synthesis/rod_2f85_antipodal.yaml\n");
    EXPECT_NE(
        both.find(":4:12: error: synthesis: give datasets or a synthesis job whose dataset is evaluated, not both"),
        std::string::npos)
        << both;
    const std::string missing = refusal("synthesis: nowhere.yaml\n" + rest);
    EXPECT_NE(missing.find(":1:12: error: synthesis: no such file: "), std::string::npos) << missing;
    const std::string listed = refusal("synthesis: [a.yaml]\n" + rest);
    EXPECT_NE(listed.find(":1:12: error: synthesis: expected the path of a synthesis job"), std::string::npos)
        << listed;
}

TEST_F(EvaluationFileTest, MissingFilesAndSectionsAreNamed) {
    const std::string text = refusal("datasets: [nowhere.yaml]\nobject: {mesh: none.stl}\n");
    EXPECT_NE(text.find(":1:12: error: datasets/0: no such file: "), std::string::npos) << text;
    EXPECT_NE(text.find(":2:16: error: object/mesh: no such file: "), std::string::npos) << text;
    EXPECT_NE(text.find("error: gripper: required key is missing"), std::string::npos) << text;
    EXPECT_NE(refusal("datasets: []\n").find("datasets: expected a list of dataset files"), std::string::npos);
    EXPECT_NE(refusal("[1, 2]\n").find("expected a map"), std::string::npos);
    // A device, a folder and a FIFO are there, and said to be what they are rather than missing.
    const std::string device = refusal("datasets: [/dev/zero]\nobject: {mesh: /tmp}\n");
    EXPECT_NE(device.find(":1:12: error: datasets/0: not a regular file: /dev/zero"), std::string::npos) << device;
    EXPECT_NE(device.find(":2:16: error: object/mesh: a folder, not a file: /tmp"), std::string::npos) << device;
}

}  // namespace
