// Run-time grasp selection (thesis §4.2, docs/domain.md §7): a cascade of scoring plugins ranks a dataset's candidates
// for one request. This is the library API the daemon calls; `grasp select` is a thin layer over it.
//
// Cost of a candidate = Σ over stages of the stage's contribution (metric / weight, never negative); a stage's
// verdict discards. The answer is the feasible candidates of lowest cost, ties broken by the candidate's number
// (candidate_2 before candidate_10), so the same request always gives the same answer.
//
// Cheap stages run over all candidates, in batches. Stages flagged GRASP_FLAG_EXPENSIVE (IK, collision) then run
// lazily, in ascending order of the cost so far, only until the top-k feasible candidates are certain: contributions
// are never negative, so a candidate whose cost so far already exceeds the k-th best total cannot enter the
// ranking. That gives the exhaustive answer (tested on random cascades); `evaluate_all` runs every stage on every
// survivor, in cascade order.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/geometry/pose.hpp>
#include <grasp/plugin_api/scoring.h>
#include <grasp/plugins/candidate_views.hpp>
#include <grasp/plugins/catalog.hpp>
#include <grasp/plugins/steps.hpp>
#include <grasp/util/file_text.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace grasp::plugins {
class PluginInstance;
}

namespace grasp::selection {

// The cascade file: `<order>_<heuristic>` entries (Snippet 4.11 verbatim), each a scoring plugin.
struct Cascade {
    std::filesystem::path file;
    std::vector<plugins::Step> stages;  // in cascade order
};

// Reads and checks a cascade; throws InputError with every problem (file, line, key).
Cascade load_cascade(const std::filesystem::path& file, const plugins::Catalog& catalog);

// A dataset read once and kept with its ABI views: the "pre-load" mode (load once, select many times).
class PreparedDataset {
public:
    explicit PreparedDataset(dataset::Dataset dataset, std::filesystem::path source = {});
    PreparedDataset(const PreparedDataset&) = delete;  // the views point into the candidates
    PreparedDataset& operator=(const PreparedDataset&) = delete;
    // Reads `file`; throws InputError.
    static std::shared_ptr<const PreparedDataset> load(const std::filesystem::path& file,
                                                       FileAccess access = FileAccess::map);

    const std::vector<dataset::Candidate>& candidates() const { return dataset_.candidates; }
    const std::vector<grasp_candidate>& views() const { return views_.views(); }
    std::size_t number_of(std::size_t index) const { return numbers_[index]; }  // n of candidate_<n>
    const std::filesystem::path& source() const { return source_; }

private:
    dataset::Dataset dataset_;
    plugins::CandidateViews views_;
    std::vector<std::size_t> numbers_;
    std::filesystem::path source_;
};

struct NamedFrame {
    std::string name;
    std::string parent;   // "" is the world
    geometry::Pose pose;  // in the parent
};

struct Request {
    std::shared_ptr<const PreparedDataset> dataset;
    geometry::Pose object_in_world;
    geometry::Pose tcp_in_world;
    std::vector<NamedFrame> frames;                       // workspace frame, robot base, camera ...
    const grasp_point_cloud_view* scene_cloud = nullptr;  // borrowed for the call
    const grasp_mesh_view* object_model = nullptr;        // borrowed for the call
    std::size_t top_k = 5;
    bool evaluate_all = false;
    std::size_t threads = 1;          // stages flagged thread-safe score chunks of each batch on this many threads
    double approach_distance = 0.10;  // metres back along the approach axis, for the answer's approach pose
};

struct RankedCandidate {
    std::size_t index = 0;  // in the dataset
    std::string id;
    double cost = 0.0;
    std::vector<double> terms;  // per stage (cascade order): its contribution
    geometry::Pose in_object;   // the TCP at grasp time, in the object frame
    geometry::Pose in_world;
    geometry::Pose approach_in_world;
    int method_type = 0;
    int gripper_type = 0;
    std::vector<double> gripper_parameters;
    std::vector<double> dofs;
    std::map<std::string, std::vector<double>> details;  // from the stages ("joints", ...)
};

struct StageReport {
    std::string key;     // "2_joints"
    std::string method;  // "joints"
    bool expensive = false;
    std::size_t evaluated = 0;
    std::size_t discarded = 0;
    std::map<std::string, std::size_t> reasons;  // discard reason -> count
    double seconds = 0.0;
};

struct Answer {
    bool feasible = false;
    std::vector<RankedCandidate> ranking;  // best first; at most top_k
    std::vector<StageReport> stages;       // cascade order
    std::size_t candidates = 0;
    double seconds = 0.0;
    const RankedCandidate* best() const { return ranking.empty() ? nullptr : &ranking.front(); }
};

class ChunkWorkers;

class Selector {
public:
    // Creates every stage's plugin instance (relative paths in their parameters resolve against the cascade's
    // folder); throws plugins::PluginError naming the stage.
    explicit Selector(Cascade cascade);
    ~Selector();
    Selector(const Selector&) = delete;
    Selector& operator=(const Selector&) = delete;

    const Cascade& cascade() const { return cascade_; }

    // One selection. Requests are served one at a time (plugins may keep per-request state from `prepare`).
    // Throws InputError for a bad request (including one a stage refuses in `prepare` as an invalid argument, such
    // as a missing frame) and plugins::PluginError naming the stage when a plugin fails or answers out of contract
    // (a negative or non-finite cost).
    Answer select(const Request& request);

private:
    struct Stage;
    class Evaluation;
    Cascade cascade_;
    std::vector<std::unique_ptr<Stage>> stages_;
    std::unique_ptr<ChunkWorkers> workers_;  // the threads of thread-safe stages, started on first need
    std::mutex mutex_;
};

// POST /select's answer (docs/api.md): each ranking entry with its candidate as the dataset holds it
// (dataset/candidate_json.hpp), and the best one's world poses, with the stages' details under `details`, where a
// detail cannot take the place of a member. `dataset` is the one the answer was selected from.
nlohmann::json to_json(const Answer& answer, const PreparedDataset& dataset);

}  // namespace grasp::selection
