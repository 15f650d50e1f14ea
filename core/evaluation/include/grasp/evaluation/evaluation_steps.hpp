// An evaluation taken apart, as evaluate() runs it: a plan read from the files (the trials' shared setup, each
// dataset's candidates in the order they are judged), each candidate's trials run by a trial runner (physics in
// evaluate(), a script in the tests), and a tally of every trial's outcome into the dataset's rates, codes and
// figures.
#pragma once

#include <grasp/evaluation/evaluation.hpp>
#include <grasp/evaluation/trial.hpp>

#include <array>
#include <cstdint>
#include <functional>

namespace grasp::evaluation {

struct PlannedDataset {
    std::filesystem::path file;
    dataset::Dataset dataset;
    std::vector<std::size_t> order;     // the candidates judged, by their index in the dataset
    std::optional<Selected> selection;  // when a selection chose them
};

struct EvaluationPlan {
    TrialSetup setup;             // the object, the gripper, the support and the protocol every trial shares
    Randomisation randomisation;  // the mass from the mesh's volume when the file gives none
    std::vector<PlannedDataset> datasets;
    std::size_t total_trials = 0;  // over every dataset
};

// Reads the mesh, the gripper and the datasets; with `selected` (one per dataset), its candidates in its order, else
// the first max_candidates. Throws InputError naming the file (and the key).
EvaluationPlan plan_evaluation(const EvaluationFile& evaluation, const std::vector<Selected>* selected = nullptr);

// One simulated trial: run_trial on an engine in evaluate().
using TrialRunner = std::function<TrialResult(const TrialSetup& setup, const Conditions& conditions)>;

// Every trial's outcome and figures, counted by outcome code, into a dataset's report.
class Tally {
public:
    explicit Tally(Phase last_stage);

    // A trial's outcome; `simulated` when physics ran it (its slip, tug and drop time count).
    void add(Outcome outcome, const TrialResult* simulated);
    // The candidate whose trials were the last added: ε against its success rate.
    void add_candidate(const CandidateReport& candidate);

    std::uint64_t trials() const { return trials_; }
    // The rates (one per evaluated stage, each including the ones before), the codes, the figures and ε's rank
    // correlation, into `out`.
    void finish(DatasetReport& out) const;

private:
    std::size_t stages_;
    std::array<std::uint64_t, static_cast<std::size_t>(Outcome::success) + 1> by_outcome_{};
    std::uint64_t trials_ = 0;
    std::vector<double> hold_slip_mm_, largest_tug_g_, time_to_drop_s_;
    std::vector<double> epsilons_, success_rates_;
};

// The candidate's `trials`: one refused at the prediction stage (outside the stroke, below the ε floor, a cup's
// vacuum × area under the heaviest load) fails them all there without a run; the others run with the conditions
// drawn for (seed, index, trial). Each trial goes to `tally`, then to `after_trial`, which cancels (throws Cancelled)
// by returning false. Throws InputError for a candidate posed in a frame other than the object's.
CandidateReport run_candidate(const EvaluationPlan& plan, const dataset::Candidate& candidate, std::size_t index,
                              const EvaluationFile& evaluation, const dataset::Registry& registry,
                              const TrialRunner& run, Tally& tally, const std::function<bool()>& after_trial = {});

}  // namespace grasp::evaluation
