// Its schema's default for "weight" breaks the schema's own minimum, so its defaults are not a valid config.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("default-outside-schema").config_schema(R"({
        "type": "object",
        "properties": {"weight": {"type": "number", "minimum": 0, "default": -1}},
        "additionalProperties": false})");
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer)
