// `grasp select` end to end: the real binary, the shipped cascade and sample dataset, the built plugins.
#include "plugin_harness.hpp"

#include <grasp/util/child_process.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>

using namespace grasp;
using nlohmann::json;

namespace {

std::vector<std::string> request(const std::filesystem::path& cascade) {
    return {"select",
            "--cascade",
            cascade.string(),
            "--dataset",
            (harness::source_dir() / "examples/postprocess/support_bracket/file_0.yaml").string(),
            "--object-pose",
            "0.5 0 0.02 0 0 0 1",
            "--tcp-pose",
            "0.4 0.1 0.4 1 0 0 0",
            "--frame",
            "picking_box_center=0.5 0 0 0 0 0 1"};
}

const std::filesystem::path shipped = harness::source_dir() / "examples/selection/geometric_cascade.yaml";

TEST(Select, TheShippedCascadeChoosesAndExplainsItself) {
    auto arguments = request(shipped);
    arguments.push_back("--json");
    const ProcessResult result = harness::run_grasp(arguments);
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    const json answer = json::parse(result.standard_output);
    ASSERT_TRUE(answer.at("feasible"));
    ASSERT_FALSE(answer.at("ranking").empty());
    EXPECT_EQ(answer.at("best").at("id"), answer.at("ranking")[0].at("id"));
    double previous = 0.0;
    for (const json& ranked : answer.at("ranking")) {
        double sum = 0.0;
        for (const auto& [stage, term] : ranked.at("terms").items()) sum += term.get<double>();
        EXPECT_NEAR(sum, ranked.at("cost").get<double>(), 1e-12) << "the cost is the sum of the stages' terms";
        EXPECT_GE(ranked.at("cost").get<double>(), previous) << "ranked best first";
        previous = ranked.at("cost").get<double>();
    }
    std::size_t discarded = 0;
    for (const auto& [stage, count] : answer.at("discarded").items()) discarded += count.get<std::size_t>();
    EXPECT_EQ(discarded + answer.at("ranking").size(), 20u)
        << "every candidate is either ranked or discarded (top 5 > feasible)";
    EXPECT_EQ(answer.at("best").at("pose").at("position").size(), 3u);
    EXPECT_EQ(answer.at("best").at("gripper").at("type"), 1);

    const ProcessResult human = harness::run_grasp(request(shipped));
    EXPECT_EQ(human.exit_code, 0);
    EXPECT_NE(human.standard_output.find("best: " + answer.at("best").at("id").get<std::string>()), std::string::npos);
    EXPECT_NE(human.standard_output.find("angle above max_angle_threshold"), std::string::npos)
        << human.standard_output;
}

std::vector<std::string> every_heuristic_request() {
    const auto selection = harness::source_dir() / "examples/selection";
    auto arguments = request(selection / "every_heuristic.yaml");
    const std::vector<std::string> scene{
        "--model", (selection / "support_bracket.stl").string(), "--model-scale", "0.1",
        "--cloud", (selection / "table_scene.pcd").string(),     "--json"};
    arguments.insert(arguments.end(), scene.begin(), scene.end());
    return arguments;
}

TEST(Select, EveryHeuristicWithModelAndCloudAgreesWithTheExhaustiveRun) {
    auto arguments = every_heuristic_request();
    const ProcessResult lazy = harness::run_grasp(arguments);
    ASSERT_EQ(lazy.exit_code, 0) << lazy.standard_error;
    arguments.push_back("--all");
    const ProcessResult all = harness::run_grasp(arguments);
    ASSERT_EQ(all.exit_code, 0) << all.standard_error;
    const json a = json::parse(lazy.standard_output), b = json::parse(all.standard_output);
    EXPECT_EQ(a.at("ranking"), b.at("ranking")) << "lazy evaluation gives the exhaustive ranking";
    EXPECT_EQ(a.at("best").at("details").at("joints").size(), 6u) << "the UR5's solution";
    EXPECT_EQ(a.at("best").at("details").at("approach_joints").size(), 6u);
    EXPECT_GT(b.at("discarded").at("9_collision").get<int>(), 0) << "side grasps at the base touch the table";
    EXPECT_EQ(a.at("stages").size(), 10u);
    for (const json& stage : a.at("stages")) EXPECT_GT(stage.at("evaluated").get<int>(), 0) << stage.dump();
}

// The README promises that the same request always gives the same answer. IK's budget is counted in iterations, not
// milliseconds (its wall-clock limit is a safety cap that discards with its own reason), so two processes spinning
// on the machine's cores change nothing: lazy and exhaustive, loaded and not, the ranking is the same.
TEST(Select, TheAnswerIsTheSameOnAMachineLoadedWithTwoBusyProcesses) {
    auto arguments = every_heuristic_request();
    const ProcessResult quiet = harness::run_grasp(arguments);
    ASSERT_EQ(quiet.exit_code, 0) << quiet.standard_error;
    const json reference = json::parse(quiet.standard_output).at("ranking");
    ASSERT_FALSE(reference.empty());
    std::vector<std::unique_ptr<ChildProcess>> load;
    for (int i = 0; i < 2; ++i) {
        load.push_back(std::make_unique<ChildProcess>(std::vector<std::string>{"while :; do :; done"},
                                                      ChildProcess::Options{.through_shell = true}));
    }
    for (int round = 0; round < 2; ++round) {
        for (const bool exhaustive : {false, true}) {
            auto loaded_arguments = arguments;
            if (exhaustive) loaded_arguments.push_back("--all");
            const ProcessResult loaded = harness::run_grasp(loaded_arguments);
            ASSERT_EQ(loaded.exit_code, 0) << loaded.standard_error;
            EXPECT_EQ(json::parse(loaded.standard_output).at("ranking"), reference)
                << (exhaustive ? "--all" : "lazy") << ", round " << round << ", under load";
        }
    }
    for (auto& busy : load) EXPECT_TRUE(busy->running()) << "the load lasted the whole test";
}

TEST(Select, NoneFeasibleExitsOneAndBadInputExitsTwo) {
    harness::TemporaryFolder folder;
    const auto strict = folder.path() / "strict.yaml";
    std::ofstream(strict) << "0_euclidean: {weight: 1, distance_threshold: 0.01}\n";
    auto arguments = request(strict);
    arguments.push_back("--json");
    const ProcessResult none = harness::run_grasp(arguments);
    EXPECT_EQ(none.exit_code, 1) << none.standard_error;
    EXPECT_EQ(json::parse(none.standard_output).at("discarded").at("0_euclidean"), 20);

    auto bad_pose = request(shipped);
    bad_pose[6] = "0.5 0 0.02";
    const ProcessResult pose = harness::run_grasp(bad_pose);
    EXPECT_EQ(pose.exit_code, 2);
    EXPECT_NE(pose.standard_error.find("--object-pose"), std::string::npos) << pose.standard_error;

    const auto broken = folder.path() / "broken.yaml";
    std::ofstream(broken) << "0_depth:\n  weight: 0.5\n";
    const ProcessResult cascade = harness::run_grasp(request(broken));
    EXPECT_EQ(cascade.exit_code, 2);
    EXPECT_NE(cascade.standard_error.find("broken.yaml:2:"), std::string::npos) << cascade.standard_error;
    EXPECT_NE(cascade.standard_error.find("0_depth/weight"), std::string::npos) << cascade.standard_error;

    // Values only the plugin can judge, or that JSON cannot carry, are still bad input: 2, at the file and line.
    const auto crossed = folder.path() / "crossed.yaml";
    std::ofstream(crossed) << "0_roll:\n  weight: 1\n  min_angle_threshold: 30\n  max_angle_threshold: -30\n";
    const ProcessResult thresholds = harness::run_grasp(request(crossed));
    EXPECT_EQ(thresholds.exit_code, 2) << thresholds.standard_error;
    EXPECT_NE(
        thresholds.standard_error.find("crossed.yaml:1:1: error: 0_roll: the plugin refused its configuration: "
                                       "invalid config: min_angle_threshold: must not exceed max_angle_threshold"),
        std::string::npos)
        << thresholds.standard_error;
    const auto infinite = folder.path() / "infinite.yaml";
    std::ofstream(infinite) << "0_euclidean:\n  weight: .inf\n";
    const ProcessResult inf = harness::run_grasp(request(infinite));
    EXPECT_EQ(inf.exit_code, 2) << inf.standard_error;
    EXPECT_NE(inf.standard_error.find("infinite.yaml:2:11: error: 0_euclidean/weight: .inf is not a finite number"),
              std::string::npos)
        << inf.standard_error;

    auto bad_model = request(shipped);
    bad_model.push_back("--model");
    bad_model.push_back((harness::source_dir() / "README.md").string());
    const ProcessResult model = harness::run_grasp(bad_model);
    EXPECT_EQ(model.exit_code, 2);
    EXPECT_NE(model.standard_error.find("README.md"), std::string::npos) << model.standard_error;

    auto no_frame = request(shipped);
    no_frame.resize(no_frame.size() - 2);
    const ProcessResult frame = harness::run_grasp(no_frame);
    EXPECT_EQ(frame.exit_code, 2) << "a request without the frame a stage needs is bad input";
    EXPECT_NE(frame.standard_error.find("6_workspace"), std::string::npos) << frame.standard_error;
}

}  // namespace
