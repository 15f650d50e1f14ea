// The bridge between the dataset model and the ABI's borrowed candidate views and host-owned sink.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/plugin_api/sink.h>

#include <unordered_set>
#include <string>
#include <vector>

namespace grasp::plugins {

// Views of `candidates` for one call; the candidates must outlive it and stay unchanged.
class CandidateViews {
public:
    explicit CandidateViews(const std::vector<dataset::Candidate>& candidates);
    grasp_candidate_array array() const;
    const std::vector<grasp_candidate>& views() const { return views_; }

private:
    std::vector<std::string> extra_json_;
    std::vector<grasp_candidate> views_;
};

// Collects what a plugin emits. A candidate derived from `sources[i]` keeps that source's unknown keys (exactly as
// read) unless the plugin's extra_json changes them. A NULL id is numbered after the highest id collected so far;
// a repeated id is refused.
class CandidateCollector {
public:
    // `source_views`, when given, are the views the plugin was called with (saves re-encoding unknown keys).
    // `keep_origins` false drops the provenance notes (they cost a string per candidate).
    explicit CandidateCollector(const std::vector<dataset::Candidate>* sources = nullptr,
                                const CandidateViews* source_views = nullptr, bool keep_origins = true);

    const grasp_candidate_sink* sink() const { return &sink_; }
    std::vector<dataset::Candidate>& candidates() { return candidates_; }
    const std::vector<std::string>& origins() const { return origins_; }  // per candidate ("" when none), if kept
    const std::vector<int64_t>& source_indices() const { return source_indices_; }  // per candidate, -1 for new
    const std::string& first_error() const { return first_error_; }

private:
    static grasp_status emit(void* self, const grasp_candidate* candidate, int64_t source_index, const char* origin);
    grasp_status add(const grasp_candidate& candidate, int64_t source_index, const char* origin);
    bool same_extras_as_source(const char* extra_json, int64_t source_index) const;
    bool seen(std::size_t index) const;
    void remember(std::size_t index);

    const std::vector<dataset::Candidate>* sources_;
    const CandidateViews* source_views_;
    grasp_candidate_sink sink_;
    std::vector<dataset::Candidate> candidates_;
    std::vector<std::string> origins_;
    std::vector<int64_t> source_indices_;
    // The n of every candidate_<n> collected: those above all before them (the usual order, and every numbered one)
    // in a sorted list, the rest in a set.
    std::vector<std::size_t> ascending_ids_;
    std::unordered_set<std::size_t> other_ids_;
    bool keep_origins_;
    std::size_t next_index_ = 0;  // one past the highest n collected
    std::string first_error_;
};

// Unknown keys as the JSON object plugins see (section extras nested under the section name).
std::string extras_to_json(const std::vector<dataset::ExtraKey>& extras);

}  // namespace grasp::plugins
