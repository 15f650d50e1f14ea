// Running an evaluation file: every candidate of every dataset through the prediction stage and its randomised
// physics trials, tallied into the four rates with their Wilson intervals, the outcome codes, the continuous figures
// and the prediction times (docs/evaluation.md).
#pragma once

#include <grasp/dataset/registry.hpp>
#include <grasp/evaluation/evaluation_file.hpp>

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::evaluation {

struct CandidateReport {
    std::string id;
    std::optional<double> epsilon;  // the dataset's analytic figure, when it has one
    bool predicted = false;         // passed the prediction stage
    int trials = 0;
    int successes = 0;  // trials that passed every evaluated stage
    std::map<std::string, int> outcomes;
};

struct RateReport {
    std::string name;  // GPSR, GRSR, GHSR, HGSR
    std::uint64_t passed = 0;
    std::uint64_t trials = 0;
    Interval interval;
};

// At one stage, on the candidates both simulated and judged there by a robot's trial log: how often the simulator's
// verdict, and the analytic one, are the robot's. A verdict is "passed" when at least half of the candidate's trials
// passed the stage (the analytic verdict: the prediction stage passed).
struct Agreement {
    std::string rate;  // GRSR, GHSR or HGSR: the stage's
    int candidates = 0;
    int simulated_agrees = 0;
    int analytic_agrees = 0;
};

struct RealTrials {
    std::vector<std::filesystem::path> logs;
    std::size_t trials = 0;
    std::vector<RateReport> rates;  // from GRSR on: the logged trials that passed, over those that judged the stage
    std::vector<Agreement> agreement;
    std::vector<std::string> unknown_candidates;  // named by a log, absent from the dataset
};

// A selection's answer for one dataset (the evaluation's `selection`, run by the host): its ranking and how long it
// took (Run-GPT).
struct Selected {
    std::vector<std::string> ranking;  // candidate ids, best first
    double seconds = 0.0;
};

// The synthesis run that made a dataset (the evaluation's `synthesis`, run by the host): Offline-GPT, per dataset and
// per candidate made, on the wall clock and in the CPU time of the process (the plugin's threads included).
struct Synthesised {
    std::filesystem::path job;
    std::string plugin;
    std::size_t candidates = 0;
    double seconds = 0.0;
    double cpu_seconds = 0.0;
    // Per candidate made; 0 when it made none.
    double seconds_per_candidate() const { return candidates ? seconds / static_cast<double>(candidates) : 0.0; }
    double cpu_seconds_per_candidate() const {
        return candidates ? cpu_seconds / static_cast<double>(candidates) : 0.0;
    }
};

struct DatasetReport {
    std::filesystem::path dataset;
    std::vector<RateReport> rates;        // one per evaluated stage, each including the ones before
    std::map<std::string, int> outcomes;  // over every trial
    std::vector<CandidateReport> candidates;
    std::vector<double> hold_slip_mm;                // of every trial that held
    std::vector<double> largest_tug_g;               // of every trial that reached handling
    std::vector<double> time_to_drop_s;              // of every trial that dropped the object
    std::optional<double> epsilon_rank_correlation;  // Spearman's, ε against the simulated success rate
    double run_seconds = 0.0;  // wall-clock time of the trials (Run-GPT is selection's; this is the evaluation's)
    double seconds_per_trial = 0.0;
    std::optional<RealTrials> real;        // when trial logs name this dataset (or no dataset)
    std::optional<Selected> selection;     // when a selection chose the candidates
    std::optional<Synthesised> synthesis;  // when the evaluation ran the job that made the dataset
};

struct Report {
    std::string engine;
    std::vector<DatasetReport> datasets;
};

struct Cancelled : std::runtime_error {
    Cancelled() : std::runtime_error("cancelled") {}
};

// `progress(done, total)` is called once everything is read (done = 0) and after each trial; returning false
// cancels (throws Cancelled). With `selected` (one per dataset), only its candidates are evaluated, in its order,
// each with the draws it has in the whole dataset. An evaluation of a synthesis job needs its dataset made first
// (`datasets`, as the host sets it). Throws InputError for a dataset, mesh or gripper that cannot be
// read, naming the file (and the key).
// Gripper parameters are read by the registry's names for them (grasp_width, pre_grasp_width), whatever the layout.
Report evaluate(const EvaluationFile& evaluation, const physics::Engine& engine, const dataset::Registry& registry,
                const std::function<bool(std::size_t, std::size_t)>& progress = {},
                const std::vector<Selected>* selected = nullptr);

nlohmann::json to_json(const Report& report);

}  // namespace grasp::evaluation
