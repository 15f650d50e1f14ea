// The grasp dataset standard (docs/domain.md §2): one dataset per (gripper, object) pair, entries `candidate_<id>`.
#pragma once

#include <grasp/geometry/pose.hpp>
#include <grasp/util/diagnostic.hpp>

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace grasp::dataset {

// A key outside the standard, kept so that it is written back (forward compatibility).
struct ExtraKey {
    std::string section;  // "" for the candidate itself, or "method", "gripper", "position", "orientation"
    std::string key;
    YAML::Node value;
};

// Where a candidate was read. The file is shared by every candidate of it: a path per candidate costs two
// allocations each time a step copies the candidate.
struct CandidateSource {
    std::shared_ptr<const std::filesystem::path> file;  // null for a candidate made in memory
    int line = 0;
    int column = 0;
    SourceLocation location() const { return {file ? *file : std::filesystem::path(), line, column}; }
};

struct Candidate {
    std::string id;  // "candidate_12"
    int method_type = 0;
    int gripper_type = 0;
    std::vector<double> gripper_parameters;
    std::vector<double> dofs;
    std::string parent_frame_id;  // "" is the object frame
    geometry::Pose pose;          // the TCP at grasp time, in the parent frame
    std::vector<ExtraKey> extras;
    CandidateSource source;
};

struct Dataset {
    std::vector<Candidate> candidates;
    // Top-level entries that are not candidates, kept in file order.
    std::vector<std::pair<std::string, YAML::Node>> extras;
};

std::string candidate_id(std::size_t index);

// A candidate's own extra key (`width: 0.04`) as a number: a plain scalar that is a finite number, else nothing.
std::optional<double> extra_number(const Candidate& candidate, const std::string& key);
// Sets (or adds) the candidate's own extra key to a number, written as the dataset writer writes numbers.
void set_extra_number(Candidate& candidate, const std::string& key, double value);
// What a candidate's quality is wherever it is read (a viewer's colours, a conversion, a report): its `quality`
// extra, which synthesis plugins that grade their candidates write.
std::optional<double> quality_of(const Candidate& candidate);

// Parses "candidate_<n>" (n without leading zeros); false for anything else.
bool parse_candidate_id(const std::string& key, std::size_t& index);

}  // namespace grasp::dataset
