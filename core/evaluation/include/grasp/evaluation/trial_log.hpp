// Trials run on a real robot, as a YAML log (docs/evaluation.md, "Real trials"): per trial the candidate, its outcome
// code, the last phase it entered and optional figures. The evaluation reads logs beside its simulated trials and
// tells how often the simulator's verdict and the analytic one match the robot's.
#pragma once

#include <grasp/evaluation/trial.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grasp::evaluation {

struct LoggedTrial {
    std::string candidate;  // candidate_<id>
    Outcome outcome = Outcome::success;
    Phase reached = Phase::handling;  // the last phase entered
    std::optional<double> slip_mm;
    std::optional<double> time_s;
    std::string note;
    int line = 0;  // in the log, for messages

    // Whether the trial says anything about `stage`: it failed at or before it, or went on to it. A cell that stopped
    // its trials after the hold judged nothing about handling.
    bool judged(Phase stage) const;
    bool passed(Phase stage) const;  // judged, and neither failed at `stage` nor before
};

struct TrialLog {
    std::filesystem::path file;
    std::string dataset;  // the dataset's file name the trials were run from; empty: any
    std::vector<LoggedTrial> trials;
};

inline constexpr const char* trial_log_format = "grasp-trial-log/1";

// Strict: an unknown or repeated key, an unknown outcome or phase, an outcome in a phase after the one reached, a
// negative figure: each is refused with file:line:key, in the file's order (InputError).
TrialLog read_trial_log(const std::filesystem::path& file);

}  // namespace grasp::evaluation
