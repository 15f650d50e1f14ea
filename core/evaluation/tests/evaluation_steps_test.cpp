// The evaluation's steps on their own (evaluation_steps.hpp): the tally of outcomes into rates and codes, and a
// candidate's trials run by a scripted runner, so that what evaluate() does with physics' answers is checked without
// physics.
#include <grasp/evaluation/evaluation_steps.hpp>
#include <grasp/evaluation/html_report.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

namespace {

using namespace grasp;
using namespace grasp::evaluation;

TEST(Tally, EachStagesRatePassesWhatFailedOnlyLaterAndCodesAreCountedByName) {
    Tally tally(Phase::handling);
    TrialResult held;
    held.reached = Phase::handling;
    held.hold_slip_mm = 0.4;
    held.largest_tug_g = 1.0;
    TrialResult dropped;
    dropped.outcome = Outcome::dropped_on_hold;
    dropped.reached = Phase::holding;
    dropped.time_to_drop_s = 0.7;
    tally.add(Outcome::success, &held);
    tally.add(Outcome::success, &held);
    tally.add(Outcome::dropped_on_hold, &dropped);
    tally.add(Outcome::no_contact, nullptr);
    tally.add(Outcome::outside_stroke, nullptr);  // refused at the prediction stage, never simulated
    DatasetReport out;
    tally.finish(out);
    ASSERT_EQ(out.rates.size(), 4u);
    const std::vector<std::pair<std::string, std::uint64_t>> expected = {
        {"GPSR", 4}, {"GRSR", 3}, {"GHSR", 2}, {"HGSR", 2}};
    for (std::size_t s = 0; s < 4; ++s) {
        EXPECT_EQ(out.rates[s].name, expected[s].first);
        EXPECT_EQ(out.rates[s].passed, expected[s].second) << expected[s].first;
        EXPECT_EQ(out.rates[s].trials, 5u);
        EXPECT_LE(out.rates[s].interval.low, static_cast<double>(expected[s].second) / 5.0);
        EXPECT_GE(out.rates[s].interval.high, static_cast<double>(expected[s].second) / 5.0);
    }
    EXPECT_EQ(out.outcomes, (std::map<std::string, int>{
                                {"SUCCESS", 2}, {"DROPPED_ON_HOLD", 1}, {"NO_CONTACT", 1}, {"OUTSIDE_STROKE", 1}}));
    EXPECT_EQ(out.hold_slip_mm, (std::vector<double>{0.4, 0.4}));
    EXPECT_EQ(out.largest_tug_g, (std::vector<double>{1.0, 1.0}));
    EXPECT_EQ(out.time_to_drop_s, std::vector<double>{0.7});
}

TEST(Tally, EvaluatesOnlyTheStagesAskedFor) {
    Tally tally(Phase::reaching);
    tally.add(Outcome::success, nullptr);
    DatasetReport out;
    tally.finish(out);
    ASSERT_EQ(out.rates.size(), 2u);
    EXPECT_EQ(out.rates.back().name, "GRSR");
}

class RunCandidate : public ::testing::Test {
protected:
    RunCandidate() {
        plan.setup.gripper = physics::ParallelJaw{};  // the 2F-85's defaults: an 85 mm stroke
        evaluation.trials = 3;
        evaluation.seed = 7;
        candidate.id = "candidate_4";
        candidate.gripper_type = 1;
        candidate.gripper_parameters = {125, 0.1, 0.08, 0.04, 0.08, 0};
    }
    TrialRunner scripted(std::vector<Outcome> outcomes) {
        return [this, outcomes](const TrialSetup& setup, const Conditions& conditions) {
            runs.push_back(conditions);
            seen_opening = setup.pre_grasp_opening_m;
            TrialResult result;
            result.outcome = outcomes.at(runs.size() - 1);
            return result;
        };
    }

    const dataset::Registry registry = dataset::Registry::load(harness::source_dir() / "configs" / "registry.yaml");
    EvaluationPlan plan;
    EvaluationFile evaluation;
    dataset::Candidate candidate;
    std::vector<Conditions> runs;
    std::optional<double> seen_opening;
};

TEST_F(RunCandidate, RunsEachTrialWithTheDrawsOfItsIndexInTheDataset) {
    Tally tally(Phase::handling);
    const CandidateReport report =
        run_candidate(plan, candidate, 4, evaluation, registry,
                      scripted({Outcome::success, Outcome::slipped_on_lift, Outcome::success}), tally);
    ASSERT_EQ(runs.size(), 3u);
    for (std::uint64_t t = 0; t < 3; ++t) {
        const Conditions drawn = draw_conditions(plan.randomisation, 7, 4, t);
        EXPECT_EQ(runs[t].friction, drawn.friction) << "trial " << t;
        EXPECT_EQ(runs[t].mass_kg, drawn.mass_kg) << "trial " << t;
    }
    EXPECT_NE(runs[0].friction, draw_conditions(plan.randomisation, 7, 0, 0).friction) << "index 4's, not the first's";
    EXPECT_EQ(seen_opening, 0.08) << "pre-opened at the pre_grasp_width, by name";
    EXPECT_EQ(report.successes, 2);
    EXPECT_TRUE(report.predicted);
    EXPECT_EQ(report.outcomes, (std::map<std::string, int>{{"SUCCESS", 2}, {"SLIPPED_ON_LIFT", 1}}));
    EXPECT_EQ(tally.trials(), 3u);
}

TEST_F(RunCandidate, AGraspWiderThanTheStrokeFailsEveryTrialAtThePredictionWithoutARun) {
    candidate.gripper_parameters[3] = 0.09;
    Tally tally(Phase::handling);
    const CandidateReport report = run_candidate(plan, candidate, 0, evaluation, registry, scripted({}), tally);
    EXPECT_TRUE(runs.empty());
    EXPECT_FALSE(report.predicted);
    EXPECT_EQ(report.outcomes, (std::map<std::string, int>{{"OUTSIDE_STROKE", 3}}));
}

TEST_F(RunCandidate, ACancelStopsAfterTheTrialItFollowsAndAFramedGraspIsRefused) {
    Tally tally(Phase::handling);
    int calls = 0;
    EXPECT_THROW(run_candidate(plan, candidate, 0, evaluation, registry, scripted({Outcome::success}), tally,
                               [&] { return ++calls < 1; }),
                 Cancelled);
    EXPECT_EQ(runs.size(), 1u);
    candidate.parent_frame_id = "picking_box";
    EXPECT_THROW(run_candidate(plan, candidate, 0, evaluation, registry, scripted({}), tally), InputError);
}

// The report is a page of its own: the rates and codes are on it, and what a file named is escaped, not markup.
TEST(HtmlReport, ShowsTheRatesAndCodesAndEscapesWhatFilesNamed) {
    Tally tally(Phase::handling);
    tally.add(Outcome::success, nullptr);
    tally.add(Outcome::no_contact, nullptr);
    Report report;
    report.engine = "mujoco <2.2.2>";
    DatasetReport dataset;
    dataset.dataset = "grasps & <more>.yaml";
    tally.finish(dataset);
    CandidateReport candidate;
    candidate.id = "candidate_<1>";
    candidate.trials = 2;
    candidate.successes = 1;
    candidate.outcomes = {{"SUCCESS", 1}, {"NO_CONTACT", 1}};
    dataset.candidates.push_back(candidate);
    report.datasets.push_back(dataset);
    EvaluationFile evaluation;
    evaluation.mesh = "meshes/<rod>.stl";
    evaluation.gripper = "grippers/robotiq_2f_85.yaml";
    const std::string page = html_report(report, evaluation);
    for (const char* shown : {"GPSR", "GRSR", "GHSR", "HGSR", "NO_CONTACT", "candidate_&lt;1&gt;", "&lt;rod&gt;.stl",
                              "mujoco &lt;2.2.2&gt;"}) {
        EXPECT_NE(page.find(shown), std::string::npos) << shown;
    }
    EXPECT_EQ(page.find("<rod>"), std::string::npos);
    EXPECT_EQ(page.find("candidate_<1>"), std::string::npos);
    EXPECT_EQ(page.find("<script"), std::string::npos) << "the page runs no script";
}

}  // namespace
