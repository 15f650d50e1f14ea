// A well-behaved scorer the broken plugins start from, so each differs from it in exactly one way.
#pragma once

#include <grasp/sdk/plugin.hpp>

namespace broken {

inline constexpr const char* schema = R"({"type": "object", "properties": {}, "additionalProperties": false})";

class MinimalScorer : public grasp::sdk::ScoringPlugin {
public:
    MinimalScorer(const grasp::sdk::Host&, const nlohmann::json&) {}
    void score(const grasp_scoring_context&, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            output.costs[i] = 1.0;
            output.verdicts[i] = GRASP_VERDICT_KEEP;
        }
    }
};

// The metadata of a well-behaved broken plugin: `static constexpr auto metadata = BROKEN_METADATA("name");`, with
// a field changed after it where the fault is in the metadata.
#define BROKEN_METADATA(name_)                       \
    grasp::sdk::Metadata()                           \
        .id("org.adaptive-grasp.test.broken-" name_) \
        .name("broken_" name_)                       \
        .vendor("Adaptive Grasp Planner tests")      \
        .version("0.0.1")                            \
        .description("A plugin broken on purpose.")  \
        .license("Apache-2.0")                       \
        .config_schema(broken::schema)

}  // namespace broken
