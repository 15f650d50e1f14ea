// Its schema allows weights up to 10, but it fails with an internal error above 5: the schema promises more than the
// plugin does.
#include "minimal_scorer.hpp"

#include <stdexcept>

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    static constexpr auto metadata = BROKEN_METADATA("fails-valid-config").config_schema(R"({
        "type": "object",
        "properties": {"weight": {"type": "number", "minimum": 0, "maximum": 10, "default": 1}},
        "additionalProperties": false})");
    Scorer(const grasp::sdk::Host& host, const nlohmann::json& config) : MinimalScorer(host, config) {
        if (grasp::sdk::Config(config).get<double>("weight", 1.0) > 5) throw std::logic_error("weight table overflow");
    }
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
