// Reads "weight" only when it is a number and silently uses 1 otherwise: weight: "heavy" would go unnoticed.
#include "minimal_scorer.hpp"

namespace {
inline constexpr const char* weight_schema = R"({
    "type": "object",
    "properties": {"weight": {"type": "number", "minimum": 0, "default": 1}},
    "additionalProperties": false})";

class Scorer final : public broken::MinimalScorer {
public:
    static constexpr auto metadata = BROKEN_METADATA("accepts-wrong-type").config_schema(weight_schema);
    Scorer(const grasp::sdk::Host& host, const nlohmann::json& config) :
        MinimalScorer(host, config),
        weight_(config.contains("weight") && config["weight"].is_number() ? config["weight"].get<double>() : 1.0) {}
    void score(const grasp_scoring_context&, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            output.costs[i] = weight_;
            output.verdicts[i] = GRASP_VERDICT_KEEP;
        }
    }

private:
    double weight_;
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
