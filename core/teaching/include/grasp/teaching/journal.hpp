// The taught grasps of a mimic-grasping session, made durable one by one (docs/domain.md §4: no grasp acknowledged to
// the tool may be lost). Every change is one JSON line appended to the journal and fsync'ed before the call returns, so
// after a crash, kill -9 or power cut the session reopens with every grasp the tool was told about. A line torn by the
// crash itself (the last one, without its newline, unparseable) is moved aside to <journal>.torn with a warning; a last
// record complete but for its newline is kept. Anything else unreadable is an error that names the line, and the
// journal is left as it was.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/util/diagnostic.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <vector>

namespace grasp::teaching {

struct TaughtGrasp {
    uint64_t sequence = 0;         // 1, 2, ... in the order taught; never reused in a journal
    dataset::Candidate candidate;  // in the object frame
    geometry::Pose tool_in_world;  // what the localisers said, kept for audits and recalibration
    geometry::Pose object_in_world;
    double tool_quality = 0.0, object_quality = 0.0;
    std::string taught_at;  // UTC, ISO 8601
};

// The last change the tool has not been told of: journaled, then graspd died (or the link dropped) before the
// answer went out. The tool waits in Saving or Cancelling for it across a restart.
struct Unanswered {
    enum class Change { added, removed } change;
    uint64_t sequence;
};

class Journal {
public:
    // Opens (creating if needed) and replays `file`. Throws InputError naming the line it cannot read.
    explicit Journal(std::filesystem::path file, std::vector<Diagnostic>* warnings = nullptr);
    ~Journal();
    Journal(const Journal&) = delete;
    Journal& operator=(const Journal&) = delete;

    // Appends and syncs; returns the grasp as stored (with its sequence number). A grasp with a number JSON cannot
    // hold (NaN, infinity) is refused with std::invalid_argument naming it, and nothing is written.
    const TaughtGrasp& add(TaughtGrasp grasp);
    // Removes the most recent grasp still present (the tool's cancel); nothing when there is none.
    std::optional<TaughtGrasp> remove_last();
    // Records (and syncs) that the last change's answer was given, so that a restart does not answer it again.
    void mark_answered();
    // The last add or remove when no answer was recorded after it.
    const std::optional<Unanswered>& unanswered() const { return unanswered_; }

    const std::vector<TaughtGrasp>& grasps() const { return grasps_; }
    const std::filesystem::path& file() const { return file_; }
    // The grasps as a dataset, in the order taught, each with its exported_candidate id (candidate_<sequence>).
    dataset::Dataset dataset() const;

private:
    void append(const nlohmann::json& record);
    // Replays one record; throws what is wrong with it.
    void apply(const nlohmann::json& record);
    void replay(std::vector<Diagnostic>* warnings);

    std::filesystem::path file_;
    int fd_ = -1;
    bool damaged_ = false;  // a failed append could not be cut back off
    uint64_t last_sequence_ = 0;
    std::vector<TaughtGrasp> grasps_;
    std::optional<Unanswered> unanswered_;
};

// The grasp in the object frame from the localisers' poses (docs/domain.md §4): T_object←tcp = (T_world←object)⁻¹ ·
// T_world←tcp.
geometry::Pose grasp_in_object(const geometry::Pose& tcp_in_world, const geometry::Pose& object_in_world);

// The grasp as the dataset export holds it: its id follows the journal's sequence (grasp 4 is candidate_4, in the
// GUI, the export and GET /grasps alike, also after a cancel).
dataset::Candidate exported_candidate(const TaughtGrasp& grasp);

// The grasp as the API gives it (GET /grasps, the grasp_taught event): sequence, `candidate` in the dataset's JSON
// shape (dataset/candidate_json.hpp) with its export id, the localisers' poses and qualities, taught_at. The
// journal's own file format is kept apart from this one.
nlohmann::json to_json(const TaughtGrasp& grasp);

}  // namespace grasp::teaching
