// An evaluation file (docs/evaluation.md, "The evaluation file"): which datasets, object, gripper and stages, how many
// randomised trials of each candidate, and the protocol's settings. Read strictly: an unknown or repeated key, a
// number out of its range and a missing file are errors naming the file, the line and the key.
#pragma once

#include <grasp/evaluation/statistics.hpp>
#include <grasp/evaluation/trial.hpp>
#include <grasp/evaluation/trial_log.hpp>
#include <grasp/physics/convex_parts.hpp>
#include <grasp/util/diagnostic.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace grasp::evaluation {

// What a robot would be given: a selection request whose top-k candidates are the ones evaluated (docs/evaluation.md,
// "The evaluation file"). The cascade runs in the host, which has the plugins.
struct SelectionRequest {
    std::filesystem::path cascade;
    geometry::Pose object_in_world;
    geometry::Pose tcp_in_world;
    std::size_t top = 5;
};

// The synthesis job whose dataset is evaluated (`synthesis`): the host runs it, so that its time is measured as
// Offline-GPT by the command that makes the dataset (docs/evaluation.md, "GPT").
struct SynthesisSource {
    std::filesystem::path job;
    SourceLocation named_at;  // for the host's refusals (a job on another object)
};

struct EvaluationFile {
    std::filesystem::path file;
    std::vector<std::filesystem::path> datasets;  // empty when the synthesis job is to make the dataset
    std::optional<SynthesisSource> synthesis;
    std::filesystem::path mesh;  // the object's, in the datasets' object frame
    double mesh_scale = 1.0;
    bool mass_given = false;        // else the mass is water's density × the mesh's volume
    std::filesystem::path gripper;  // a parallel-jaw description (configs/grippers/)
    bool support = true;            // support: table (default) or none
    Phase last_stage = Phase::handling;
    int trials = 10;
    std::uint64_t seed = 1;
    double epsilon_floor = 0.0;      // a candidate's `epsilon` below it fails the prediction
    std::size_t max_candidates = 0;  // the first N of each dataset; 0: all
    Randomisation randomisation;
    Protocol protocol;
    physics::Decomposition decomposition;
    std::vector<TrialLog> trial_logs;  // real trials, compared with the simulated ones
    std::optional<SelectionRequest> selection;
};

// Relative paths resolve beside the file, or else among the shipped configs (as synthesis jobs do). Datasets given
// here replace the file's (or its synthesis job's), which then need not exist.
EvaluationFile read_evaluation_file(const std::filesystem::path& file,
                                    const std::vector<std::filesystem::path>& datasets_instead = {});

}  // namespace grasp::evaluation
