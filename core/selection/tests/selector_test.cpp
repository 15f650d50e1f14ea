#include <grasp/selection/selector.hpp>

#include <grasp/dataset/candidate_json.hpp>

#include <grasp/util/installation.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

using namespace grasp;
using harness::make_candidate;

namespace {

const plugins::Catalog& catalog() {
    static const plugins::Catalog scanned = plugins::Catalog::scan(
        plugins::find_plugin_files({harness::build_dir() / "lib" / "grasp" / "plugins", harness::fixture_plugin_dir()}),
        std::chrono::seconds(10), harness::probe_helper());
    return scanned;
}

selection::Cascade cascade(const harness::TemporaryFolder& folder, const std::string& yaml) {
    const auto file = folder.path() / "cascade.yaml";
    std::ofstream(file) << yaml;
    return selection::load_cascade(file, catalog());
}

std::shared_ptr<const selection::PreparedDataset> dataset(std::vector<dataset::Candidate> candidates) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (candidates[i].id == "candidate_0") candidates[i].id = dataset::candidate_id(i);
    }
    return std::make_shared<const selection::PreparedDataset>(dataset::Dataset{std::move(candidates), {}});
}

selection::Request request(std::shared_ptr<const selection::PreparedDataset> data) {
    selection::Request r;
    r.dataset = std::move(data);
    r.object_in_world = {{1, 0, 0}, Eigen::Quaterniond::Identity()};
    r.tcp_in_world = {{1, 0, 1},
                      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))};  // looking down
    return r;
}

TEST(Selection, CostIsTheSumOfMetricsOverWeightsAndTheLowestWins) {
    harness::TemporaryFolder folder;
    selection::Selector selector(cascade(folder, "0_euclidean: {weight: 1}\n1_depth:\n  weight: 2\n"));
    // TCP 1 m above the object origin. A at 0.5 m below the TCP: euclidean 0.5, depth 0.5 -> 0.5 + 0.25.
    // B at (0.3, 0, 0.6) in the object frame: euclidean 0.5, depth 0.4 -> 0.5 + 0.2 (best).
    auto answer = selector.select(request(dataset({make_candidate({0, 0, 0.5}), make_candidate({0.3, 0, 0.6})})));
    ASSERT_TRUE(answer.feasible);
    ASSERT_EQ(answer.ranking.size(), 2u);
    EXPECT_EQ(answer.best()->id, "candidate_1");
    EXPECT_NEAR(answer.best()->cost, 0.7, 1e-12);
    EXPECT_NEAR(answer.best()->terms[0], 0.5, 1e-12);
    EXPECT_NEAR(answer.best()->terms[1], 0.2, 1e-12);
    EXPECT_NEAR(answer.ranking[1].cost, 0.75, 1e-12);
    EXPECT_TRUE(answer.best()->in_world.position.isApprox(Eigen::Vector3d(1.3, 0, 0.6)));
    EXPECT_TRUE(answer.best()->in_object.position.isApprox(Eigen::Vector3d(0.3, 0, 0.6)));
}

TEST(Selection, TiesBreakByCandidateNumber) {
    harness::TemporaryFolder folder;
    selection::Selector selector(cascade(folder, "0_euclidean: {}\n"));
    std::vector<dataset::Candidate> same{make_candidate({0, 0, 0.5}), make_candidate({0, 0, 0.5})};
    same[0].id = "candidate_10";
    same[1].id = "candidate_2";
    const auto answer = selector.select(request(dataset(same)));
    ASSERT_EQ(answer.ranking.size(), 2u);
    EXPECT_EQ(answer.ranking[0].id, "candidate_2") << "2 before 10, as numbers";
}

TEST(Selection, DiscardsAreCountedPerStageWithReasonsAndNoneFeasibleIsAnAnswer) {
    harness::TemporaryFolder folder;
    selection::Selector selector(cascade(folder,
                                         "0_depth: {weight: 1, distance_threshold: 0.6}\n"
                                         "1_roll: {weight: 150, min_angle_threshold: -35, max_angle_threshold: 35}\n"));
    const Eigen::Quaterniond down(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
    const Eigen::Quaterniond rolled = down * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitX()));
    auto answer = selector.select(request(dataset({make_candidate({0, 0, 0}, down),        // 1 m deep: depth discards
                                                   make_candidate({0, 0, 0.5}, rolled),    // roll 60°: roll discards
                                                   make_candidate({0, 0, 0.5}, down)})));  // kept
    ASSERT_TRUE(answer.feasible);
    EXPECT_EQ(answer.best()->id, "candidate_2");
    EXPECT_EQ(answer.stages[0].discarded, 1u);
    EXPECT_EQ(answer.stages[0].reasons.begin()->first, "deeper along the TCP's z axis than distance_threshold");
    EXPECT_EQ(answer.stages[1].evaluated, 2u) << "a later stage sees only the survivors";
    EXPECT_EQ(answer.stages[1].reasons.at("angle above max_angle_threshold"), 1u);

    const auto none_feasible = dataset({make_candidate({0, 0, 0}, down)});
    answer = selector.select(request(none_feasible));
    EXPECT_FALSE(answer.feasible);
    EXPECT_EQ(answer.best(), nullptr);
    const nlohmann::json json = selection::to_json(answer, *none_feasible);
    EXPECT_EQ(json.at("feasible"), false);
    EXPECT_EQ(json.at("discarded").at("0_depth"), 1);
}

// A stage's detail was written beside the best candidate's members, so one named `id` (or `pose`) replaced the
// real one; and the GUI downloaded the whole dataset after each selection to draw the ranking.
TEST(Selection, TheAnswerNestsDetailsAndCarriesEachRankedCandidate) {
    auto candidate = make_candidate({0.3, 0, 0.6});
    YAML::Node quality("0.8");
    quality.SetTag("?");  // a plain scalar, as the reader gives it
    candidate.extras.push_back({"", "quality", quality});
    const auto data = dataset({make_candidate({0, 0, 0.5}), candidate});
    selection::Answer answer;
    answer.feasible = true;
    selection::RankedCandidate best;
    best.index = 1;
    best.id = "candidate_1";
    best.details = {{"id", {7.0}}, {"joints", {0.1, 0.2}}};
    answer.ranking = {best};
    const nlohmann::json json = selection::to_json(answer, *data);
    EXPECT_EQ(json["best"]["id"], "candidate_1");
    EXPECT_EQ(json["best"]["details"]["id"], nlohmann::json::array({7.0}));
    EXPECT_EQ(json["best"]["details"]["joints"], nlohmann::json::array({0.1, 0.2}));
    EXPECT_EQ(json["ranking"][0]["candidate"], dataset::to_json(data->candidates()[1]))
        << "the candidate as GET /datasets/NAME lists it";
    EXPECT_EQ(json["ranking"][0]["candidate"]["extras"]["quality"], 0.8);
}

TEST(Selection, LazyAndThreadedEvaluationGiveTheExhaustiveAnswerOnRandomCascades) {
    std::mt19937 random(77);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t lazy_evaluations = 0, exhaustive_evaluations = 0;
    for (int trial = 0; trial < 25; ++trial) {
        harness::TemporaryFolder folder;
        std::string yaml;
        int order = 0;
        auto add = [&](const std::string& text) { yaml += std::to_string(order++) + "_" + text + "\n"; };
        add("euclidean: {weight: " + std::to_string(1 + 5 * unit(random)) + "}");
        // Expensive stages add little cost next to the cheap ones, as IK and collision checks do (they mostly filter).
        add("expensive_hash: {salt: " + std::to_string(trial) + ", scale: " + std::to_string(0.2 * unit(random)) + "}");
        if (unit(random) < 0.7)
            add("depth: {weight: " + std::to_string(1 + 5 * unit(random)) + ", distance_threshold: 1.2}");
        if (unit(random) < 0.5) add("yaw: {weight: 100, min_angle_threshold: -150, max_angle_threshold: 150}");
        if (unit(random) < 0.5)
            add("expensive_hash: {salt: " + std::to_string(100 + trial) + ", scale: 0.05, discard_percent: 60}");
        selection::Selector selector(cascade(folder, yaml));
        std::vector<dataset::Candidate> candidates;
        std::uniform_real_distribution<double> coordinate(-0.3, 0.3);
        for (int i = 0; i < 300; ++i) {
            const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
            // Coarse positions make equal costs (ties) common.
            candidates.push_back(
                make_candidate({std::round(coordinate(random) * 20) / 20, std::round(coordinate(random) * 20) / 20,
                                std::round(coordinate(random) * 20) / 20},
                               q));
        }
        std::shuffle(candidates.begin() + 1, candidates.end(), random);
        auto r = request(dataset(candidates));
        r.top_k = 1 + trial % 5;
        const selection::Answer lazy = selector.select(r);
        r.threads = 2;
        const selection::Answer threaded = selector.select(r);
        r.threads = 1;
        r.evaluate_all = true;
        const selection::Answer exhaustive = selector.select(r);
        ASSERT_EQ(threaded.ranking.size(), lazy.ranking.size());
        for (std::size_t k = 0; k < lazy.ranking.size(); ++k)
            EXPECT_EQ(threaded.ranking[k].id, lazy.ranking[k].id) << "2 threads";
        ASSERT_EQ(lazy.ranking.size(), exhaustive.ranking.size()) << yaml;
        for (std::size_t k = 0; k < lazy.ranking.size(); ++k) {
            EXPECT_EQ(lazy.ranking[k].id, exhaustive.ranking[k].id) << "trial " << trial << " rank " << k << "\n"
                                                                    << yaml;
            EXPECT_EQ(lazy.ranking[k].cost, exhaustive.ranking[k].cost);
        }
        for (std::size_t s = 0; s < lazy.stages.size(); ++s) {
            if (!lazy.stages[s].expensive) continue;
            lazy_evaluations += lazy.stages[s].evaluated;
            exhaustive_evaluations += exhaustive.stages[s].evaluated;
        }
    }
    EXPECT_LT(lazy_evaluations * 4, exhaustive_evaluations) << "lazy evaluation must save most expensive calls";
}

TEST(Selection, DetailsFromStagesReachTheAnswer) {
    harness::TemporaryFolder folder;
    selection::Selector selector(cascade(folder, "0_expensive_hash: {salt: 7, discard_percent: 0}\n"));
    const auto answer = selector.select(request(dataset({make_candidate({0, 0, 0.5})})));
    ASSERT_TRUE(answer.feasible);
    EXPECT_EQ(answer.best()->details.at("expensive_hash_salt"), std::vector<double>{7.0});
}

TEST(Selection, BadCascadesAndRequestsNameWhatIsWrong) {
    harness::TemporaryFolder folder;
    try {
        cascade(folder, "0_depth: {weight: 1}\n1_teleport: {}\nx_roll: {}\n2_roll: {weight: 0.5}\n");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        const std::string text = e.what();
        EXPECT_NE(text.find("cascade.yaml:2:1: error: 1_teleport: no scoring plugin named 'teleport' (available: "),
                  std::string::npos)
            << text;
        EXPECT_NE(text.find("cascade.yaml:3:1: error: x_roll: a step is named <order>_<heuristic>"), std::string::npos)
            << text;
        EXPECT_NE(text.find("cascade.yaml:4:"), std::string::npos) << text;
        EXPECT_NE(text.find("2_roll/weight"), std::string::npos) << text;
    }
    selection::Selector selector(cascade(folder, "0_workspace: {ws_base_frame: bin}\n"));
    auto r = request(dataset({make_candidate({0, 0, 0})}));
    r.frames.push_back({"bin", "shelf", {}});
    EXPECT_THROW(selector.select(r), InputError) << "a frame whose parent is not given";
    r.frames.push_back({"shelf", "", {{0.5, 0, 0}, Eigen::Quaterniond::Identity()}});
    EXPECT_TRUE(selector.select(r).feasible) << "parents may come after their children";
    r.frames.clear();
    try {
        selector.select(r);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(
            std::string(e.what()).find("cascade.yaml:1:1: error: 0_workspace: this request does not suit the stage: "
                                       "ws_base_frame 'bin' is not a frame of the request"),
            std::string::npos)
            << e.what();
    }
}

}  // namespace
