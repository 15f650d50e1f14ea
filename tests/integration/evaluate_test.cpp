// `grasp evaluate` end to end on a box whose outcomes are known without a simulator: a grasp from above that holds,
// one wider than the stroke (refused at prediction), one above the part (closes on nothing); the rates, the codes,
// the report (JSON, and a page whose funnel draws those rates), Ctrl-C, and bad files named with their line and key.
#include "plugin_harness.hpp"

#include <grasp/util/child_process.hpp>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

using namespace grasp;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// A 40 x 60 x 60 mm box centred on the origin, as an ASCII STL, wound outward.
std::string box_stl() {
    const double x = 0.02, y = 0.03, z = 0.03;
    const double v[8][3] = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z},
                            {-x, -y, z},  {x, -y, z},  {x, y, z},  {-x, y, z}};
    const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                              {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
    std::ostringstream stl;
    stl << "solid box\n";
    for (const auto& f : faces) {
        stl << " facet normal 0 0 0\n  outer loop\n";
        for (const int k : f) stl << "   vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
        stl << "  endloop\n endfacet\n";
    }
    return stl.str() + "endsolid box\n";
}

// Top-down grasps (approach z pointing down: the TCP turned half a turn about x), closing across the 40 mm.
std::string candidate(int id, double z, double width, double epsilon) {
    std::ostringstream text;
    text << "candidate_" << id << ":\n  method: {type: 3}\n  gripper:\n    type: 1\n    parameters: [125, 0.085, "
         << width * 1.3 << ", " << width << ", " << width * 1.3 << ", 3]\n    DOFs: []\n  parent_frame_id: \"\"\n"
         << "  position: {x: 0, y: 0, z: " << z << "}\n  orientation: {x: 1, y: 0, z: 0, w: 0}\n"
         << "  epsilon: " << epsilon << "\n  width: " << width << "\n";
    return text.str();
}

class Evaluate : public ::testing::Test {
protected:
    void SetUp() override {
        write(folder.path() / "box.stl", box_stl());
        write(folder.path() / "box.dataset.yaml",
              candidate(0, 0.01, 0.04, 0.02) + candidate(1, 0.01, 0.1, 0.03) + candidate(2, 0.13, 0.04, 0.01));
    }
    fs::path evaluation(const std::string& extra = "") {
        const fs::path file = folder.path() / "eval.yaml";
        write(file,
              "datasets: [box.dataset.yaml]\nobject: {mesh: box.stl, mass_kg: 0.2, parts: 1}\n"
              "gripper: grippers/robotiq_2f_85.yaml\ntrials: 2\nfriction: [0.6, 1.0]\n"
              "stages: [prediction, reaching, holding]\n" +
                  extra);
        return file;
    }
    harness::TemporaryFolder folder;
};

// Every element under `node` named `name`, depth first.
void collect(const boost::property_tree::ptree& node, const std::string& name,
             std::vector<const boost::property_tree::ptree*>& into) {
    for (const auto& [key, child] : node) {
        if (key == name) into.push_back(&child);
        collect(child, name, into);
    }
}

TEST_F(Evaluate, TheRatesAndCodesAreWhatTheBoxsGraspsDo) {
    const fs::path report = folder.path() / "report";
    const ProcessResult r =
        harness::run_grasp({"evaluate", evaluation().string(), "--json", "--report", report.string()});
    ASSERT_EQ(r.exit_code, 0) << r.standard_error;
    const json out = json::parse(r.standard_output);
    EXPECT_EQ(json::parse(std::ifstream(report / "report.json")), out) << "the report file is what was printed";

    // The page: well-formed, nothing fetched or run, and its funnel's bars are the rates (GPSR 4/6, GRSR and
    // GHSR 2/6), to scale.
    std::ifstream page_file(report / "report.html");
    const std::string page((std::istreambuf_iterator<char>(page_file)), std::istreambuf_iterator<char>());
    EXPECT_EQ(page.find("<script"), std::string::npos);
    EXPECT_EQ(page.find("src="), std::string::npos);
    EXPECT_EQ(page.find("href="), std::string::npos);
    boost::property_tree::ptree tree;
    std::istringstream page_stream(page);
    ASSERT_NO_THROW(boost::property_tree::read_xml(page_stream, tree)) << page.substr(0, 400);
    std::vector<const boost::property_tree::ptree*> svgs;
    collect(tree, "svg", svgs);
    ASSERT_EQ(svgs.size(), 3u) << "the funnel, the hold slips and ε against success; nothing reached handling "
                                  "or dropped, so those have no plot";
    std::vector<const boost::property_tree::ptree*> bars;
    double full = 0.0;  // the axis under the bars spans 0 to 100 %
    for (const auto& [key, child] : *svgs[0]) {
        if (key == "rect") bars.push_back(&child);
        if (key == "line" && child.get<std::string>("<xmlattr>.class") == "axis") {
            full = child.get<double>("<xmlattr>.x2") - child.get<double>("<xmlattr>.x1");
        }
    }
    ASSERT_EQ(bars.size(), 3u) << "GPSR, GRSR, GHSR";
    ASSERT_GT(full, 0.0);
    EXPECT_NEAR(bars[0]->get<double>("<xmlattr>.width"), full * 4 / 6, 0.01);
    EXPECT_NEAR(bars[1]->get<double>("<xmlattr>.width"), full * 2 / 6, 0.01);
    EXPECT_NEAR(bars[2]->get<double>("<xmlattr>.width"), full * 2 / 6, 0.01);
    for (const char* shown : {"OUTSIDE_STROKE", "NO_CONTACT", "candidate_2", "object-wise", "robotiq_2f_85"}) {
        EXPECT_NE(page.find(shown), std::string::npos) << shown;
    }
    EXPECT_NE(out.at("engine").get<std::string>().find("MuJoCo"), std::string::npos);
    const json& d = out.at("datasets").at(0);
    ASSERT_EQ(d.at("rates").size(), 3u) << "prediction, reaching, holding: no HGSR";
    const auto rate = [&](int i, const char* name, int passed) {
        EXPECT_EQ(d["rates"][i]["name"], name);
        EXPECT_EQ(d["rates"][i]["passed"], passed) << name;
        EXPECT_EQ(d["rates"][i]["trials"], 6) << name;
        EXPECT_LE(d["rates"][i]["wilson95"][0].get<double>(), passed / 6.0);
        EXPECT_GE(d["rates"][i]["wilson95"][1].get<double>(), passed / 6.0);
    };
    rate(0, "GPSR", 4);  // candidate_1 is wider than the 85 mm stroke
    rate(1, "GRSR", 2);  // candidate_2 closes on nothing
    rate(2, "GHSR", 2);
    EXPECT_EQ(d["outcomes"]["SUCCESS"], 2);
    EXPECT_EQ(d["outcomes"]["OUTSIDE_STROKE"], 2);
    EXPECT_EQ(d["outcomes"]["NO_CONTACT"], 2);
    EXPECT_EQ(d["candidates"][0]["successes"], 2);
    EXPECT_EQ(d["candidates"][1]["predicted"], false);
    EXPECT_EQ(d["hold_slip_mm"].size(), 2u);
    // ε ranks candidate_1 first and candidate_2 last; the trials rank candidate_0 first.
    ASSERT_TRUE(d["epsilon_rank_correlation"].is_number());
    EXPECT_LT(d["epsilon_rank_correlation"].get<double>(), 1.0);

    const ProcessResult text = harness::run_grasp({"evaluate", evaluation().string(), "--trials", "1"});
    ASSERT_EQ(text.exit_code, 0) << text.standard_error;
    EXPECT_NE(text.standard_output.find("GPSR  66.7 %"), std::string::npos) << text.standard_output;
    EXPECT_NE(text.standard_output.find("NO_CONTACT 1"), std::string::npos) << text.standard_output;
}

TEST_F(Evaluate, TheSameSeedGivesTheSameReportAndAnEpsilonFloorIsAPrediction) {
    const ProcessResult a = harness::run_grasp({"evaluate", evaluation().string(), "--json"});
    const ProcessResult b = harness::run_grasp({"evaluate", evaluation().string(), "--json"});
    ASSERT_EQ(a.exit_code, 0) << a.standard_error;
    json first = json::parse(a.standard_output), second = json::parse(b.standard_output);
    for (json* report : {&first, &second}) {
        (*report)["datasets"][0].erase("seconds");
        (*report)["datasets"][0].erase("seconds_per_trial");
    }
    EXPECT_EQ(first, second);
    const ProcessResult floor =
        harness::run_grasp({"evaluate", evaluation("epsilon_floor: 0.015\n").string(), "--json"});
    ASSERT_EQ(floor.exit_code, 0) << floor.standard_error;
    EXPECT_EQ(json::parse(floor.standard_output)["datasets"][0]["outcomes"]["BELOW_EPSILON_FLOOR"], 2);
}

// --dataset judges another dataset than the file's, and a part without a mass weighs as water.
TEST_F(Evaluate, DatasetsGivenOnTheCommandLineReplaceTheFilesAndAPartWeighsAsWater) {
    const fs::path file = folder.path() / "shipped.yaml";
    write(file,
          "datasets: [not_made_yet.dataset.yaml]\nobject: {mesh: box.stl, parts: 1}\n"
          "gripper: grippers/robotiq_2f_85.yaml\ntrials: 1\nstages: [prediction, reaching]\n");
    const ProcessResult missing = harness::run_grasp({"evaluate", file.string()});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.standard_error.find(":1:12: error: datasets/0: no such file: "), std::string::npos)
        << missing.standard_error;
    const ProcessResult r = harness::run_grasp(
        {"evaluate", file.string(), "--dataset", (folder.path() / "box.dataset.yaml").string(), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.standard_error;
    const json d = json::parse(r.standard_output)["datasets"][0];
    EXPECT_EQ(d["rates"][1]["name"], "GRSR");
    EXPECT_EQ(d["rates"][1]["passed"], 1) << "the 72 g box (water's density) is closed on from above";
    write(folder.path() / "open.stl",
          "solid open\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
          "   vertex 0.1 0 0\n   vertex 0 0.1 0\n  endloop\n endfacet\nendsolid open\n");
    write(file, "datasets: [box.dataset.yaml]\nobject: {mesh: open.stl}\ngripper: grippers/robotiq_2f_85.yaml\n");
    const ProcessResult open = harness::run_grasp({"evaluate", file.string()});
    EXPECT_EQ(open.exit_code, 1);
    EXPECT_NE(open.standard_error.find("object/mass_kg: is needed"), std::string::npos) << open.standard_error;
}

// An evaluation of a synthesis job runs the job, timed (Offline-GPT, in the same report), keeps the dataset it made
// beside the report (as grasp synth would have written it, byte for byte, and nowhere else), and refuses a job on
// another object than the one the trials would use.
TEST_F(Evaluate, ASynthesisJobIsRunTimedAndItsDatasetKeptWithTheReport) {
    write(folder.path() / "job.yaml",
          "plugin: antipodal\nconfig: {friction: 0.5, approach_samples: 4}\nmesh: box.stl\n"
          "gripper: grippers/robotiq_2f_85.yaml\nmax_candidates: 8\nseed: 3\noutput: box.synth.yaml\n");
    const std::string rest =
        "gripper: grippers/robotiq_2f_85.yaml\ntrials: 1\nmax_candidates: 2\n"
        "stages: [prediction, reaching]\n";
    write(folder.path() / "eval.yaml", "synthesis: job.yaml\nobject: {mesh: box.stl, mass_kg: 0.2, parts: 1}\n" + rest);
    const fs::path report = folder.path() / "report";
    const ProcessResult r =
        harness::run_grasp({"evaluate", (folder.path() / "eval.yaml").string(), "--json", "--report", report.string()});
    ASSERT_EQ(r.exit_code, 0) << r.standard_error;
    const json d = json::parse(r.standard_output)["datasets"][0];
    EXPECT_EQ(d["dataset"], (report / "box.synth.yaml").string());
    const json& made = d["synthesis"];
    EXPECT_EQ(made["plugin"], "antipodal");
    EXPECT_EQ(made["job"], (folder.path() / "job.yaml").string());
    EXPECT_EQ(made["candidates"], 8);
    EXPECT_GT(made["seconds"].get<double>(), 0.0);
    EXPECT_GT(made["cpu_seconds"].get<double>(), 0.0);
    EXPECT_NEAR(made["seconds_per_candidate"].get<double>(), made["seconds"].get<double>() / 8, 1e-12);
    EXPECT_EQ(d["candidates"].size(), 2u) << "max_candidates of the 8 made";
    EXPECT_FALSE(fs::exists(folder.path() / "box.synth.yaml")) << "the job's own output is not written";

    const ProcessResult synth = harness::run_grasp(
        {"synth", (folder.path() / "job.yaml").string(), "-o", (folder.path() / "by_synth.yaml").string()});
    ASSERT_EQ(synth.exit_code, 0) << synth.standard_error;
    const auto text = [](const fs::path& file) {
        std::ifstream in(file);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    EXPECT_EQ(text(report / "box.synth.yaml"), text(folder.path() / "by_synth.yaml"));
    const std::string page = text(report / "report.html");
    EXPECT_NE(page.find("Offline-GPT: <code>antipodal</code> made 8 candidates"), std::string::npos);

    const ProcessResult printed = harness::run_grasp({"evaluate", (folder.path() / "eval.yaml").string()});
    ASSERT_EQ(printed.exit_code, 0) << printed.standard_error;
    EXPECT_NE(printed.standard_output.find("Offline-GPT: antipodal made 8 candidates in "), std::string::npos)
        << printed.standard_output;

    fs::copy_file(folder.path() / "box.stl", folder.path() / "other.stl");
    write(folder.path() / "eval.yaml",
          "synthesis: job.yaml\nobject: {mesh: other.stl, mass_kg: 0.2, parts: 1}\n" + rest);
    const ProcessResult other = harness::run_grasp({"evaluate", (folder.path() / "eval.yaml").string()});
    EXPECT_EQ(other.exit_code, 1);
    EXPECT_NE(other.standard_error.find("eval.yaml:1:12: error: synthesis: the job synthesises on "), std::string::npos)
        << other.standard_error;
    EXPECT_NE(other.standard_error.find("other.stl"), std::string::npos) << other.standard_error;
}

// The robot agrees with the simulator on candidate_0 (held) and candidate_1 (refused by the stroke; on the robot one
// pad touched), and not on candidate_2, which the simulator closes on nothing and the robot, tried up to reaching,
// grasped: so at GRSR the simulator agrees on 2 of 3 and the analytic model (it predicted 0 and 2) on 3; at GHSR
// candidate_2 is not judged. candidate_9 is not in the dataset.
TEST_F(Evaluate, ARobotsTrialLogIsComparedWithTheSimulatorAndTheAnalyticModel) {
    write(folder.path() / "robot.yaml",
          "format: grasp-trial-log/1\ndataset: box.dataset.yaml\ntrials:\n"
          "  - {candidate: candidate_0, outcome: SUCCESS, reached: holding}\n"
          "  - {candidate: candidate_0, outcome: SUCCESS, reached: holding}\n"
          "  - {candidate: candidate_1, outcome: ONE_PAD, reached: reaching}\n"
          "  - {candidate: candidate_2, outcome: SUCCESS, reached: reaching}\n"
          "  - {candidate: candidate_9, outcome: SUCCESS, reached: holding}\n");
    const fs::path report = folder.path() / "report";
    const ProcessResult r = harness::run_grasp(
        {"evaluate", evaluation("trial_logs: [robot.yaml]\n").string(), "--json", "--report", report.string()});
    ASSERT_EQ(r.exit_code, 0) << r.standard_error;
    const json real = json::parse(r.standard_output).at("datasets").at(0).at("real");
    EXPECT_EQ(real.at("trials"), 5);
    const json& grsr = real.at("agreement").at(0);
    EXPECT_EQ(grsr.at("rate"), "GRSR");
    EXPECT_EQ(grsr.at("candidates"), 3);
    EXPECT_EQ(grsr.at("simulated_agrees"), 2);
    EXPECT_EQ(grsr.at("analytic_agrees"), 3);
    const json& ghsr = real.at("agreement").at(1);
    EXPECT_EQ(ghsr.at("candidates"), 2) << "candidate_2 was not tried beyond reaching";
    EXPECT_EQ(ghsr.at("simulated_agrees"), 2);
    EXPECT_EQ(real.at("unknown_candidates"), json::array({"candidate_9"}));
    // The robot's rates: GRSR 4 of 5 trials (candidate_1's failed), GHSR 3 of 4 judged.
    EXPECT_EQ(real.at("rates").at(0).at("passed"), 4);
    EXPECT_EQ(real.at("rates").at(0).at("trials"), 5);
    EXPECT_EQ(real.at("rates").at(1).at("passed"), 3);
    EXPECT_EQ(real.at("rates").at(1).at("trials"), 4);
    std::ifstream page_file(report / "report.html");
    const std::string page((std::istreambuf_iterator<char>(page_file)), std::istreambuf_iterator<char>());
    EXPECT_NE(page.find("Real trials"), std::string::npos);
    EXPECT_NE(page.find("2/3"), std::string::npos) << "the simulator's agreement at GRSR";

    write(folder.path() / "robot.yaml", "format: grasp-trial-log/1\ntrials:\n  - {candidate: candidate_0}\n");
    const ProcessResult bad = harness::run_grasp({"evaluate", evaluation("trial_logs: [robot.yaml]\n").string()});
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.standard_error.find("robot.yaml:3:5: error: trials/0/outcome"), std::string::npos)
        << bad.standard_error;
}

// What the robot would be given: the euclidean cascade ranks candidate_2 (13 cm up, nearest a TCP at 20 cm) first,
// so with top 1 it alone is tried, with the draws it has in the whole dataset, and the selection's time is reported.
TEST_F(Evaluate, ASelectionRequestsTopCandidatesAreTheOnesEvaluated) {
    write(folder.path() / "cascade.yaml", "1_euclidean:\n  weight: 1.0\n");
    const ProcessResult r =
        harness::run_grasp({"evaluate",
                            evaluation("selection: {cascade: cascade.yaml, object_pose: [0, 0, 0, 0, 0, 0, 1],"
                                       " tcp_pose: [0, 0, 0.2, 1, 0, 0, 0], top: 1}\n")
                                .string(),
                            "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.standard_error;
    const json d = json::parse(r.standard_output).at("datasets").at(0);
    ASSERT_EQ(d.at("candidates").size(), 1u);
    EXPECT_EQ(d.at("candidates").at(0).at("id"), "candidate_2");
    EXPECT_EQ(d.at("outcomes").at("NO_CONTACT"), 2);
    EXPECT_EQ(d.at("selection").at("ranking"), json::array({"candidate_2"}));
    EXPECT_GT(d.at("selection").at("seconds").get<double>(), 0.0);

    const ProcessResult bad = harness::run_grasp(
        {"evaluate", evaluation("selection: {cascade: cascade.yaml, object_pose: [0, 0, 0], tcp_pose: [0, 0, 0.2, 1, "
                                "0, 0, 0], top: 0}\n")
                         .string()});
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.standard_error.find("eval.yaml:7:49: error: selection/object_pose: expected [x, y, z, qx, qy, qz, "
                                      "qw]"),
              std::string::npos)
        << bad.standard_error;
    EXPECT_NE(bad.standard_error.find("selection/top: must be from 1 to 1000000"), std::string::npos)
        << bad.standard_error;
}

TEST_F(Evaluate, ABadFileIsNamedWithItsLineAndKeyAndNothingRuns) {
    const ProcessResult r = harness::run_grasp({"evaluate", evaluation("seed: many\n").string()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.standard_error.find("eval.yaml:7:7: error: seed: expected a whole number"), std::string::npos)
        << r.standard_error;
    const ProcessResult itself =
        harness::run_grasp({"evaluate", evaluation().string(), "--report", (folder.path() / "eval.yaml").string()});
    EXPECT_EQ(itself.exit_code, 2) << itself.standard_error;
}

TEST_F(Evaluate, CtrlCStopsBetweenTrialsAndWritesNothing) {
    const fs::path report = folder.path() / "report";
    ChildProcess child({harness::grasp_binary().string(), "evaluate", evaluation().string(), "--trials", "200",
                        "--report", report.string()},
                       ChildProcess::Options{});
    ASSERT_TRUE(child.wait_for_line("evaluating 600 trials", std::chrono::seconds(60)));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the first candidate's 200 trials
    ::kill(child.pid(), SIGINT);
    for (int i = 0; i < 300 && child.running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_FALSE(child.running()) << "grasp evaluate did not stop within 3 s of Ctrl-C (a trial takes 0.1 s)";
    EXPECT_EQ(child.exit_status(), 130);
    EXPECT_FALSE(fs::exists(report));
}

}  // namespace
