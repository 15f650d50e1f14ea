// expensive_hash: a scoring stage flagged GRASP_FLAG_EXPENSIVE whose cost and verdict are a hash of the candidate's
// pose (and a salt), so tests of the selection engine's lazy evaluation have an expensive stage with an
// unpredictable but deterministic answer. It counts the candidates it scored, in the "scored" detail.
#include <grasp/sdk/scoring.hpp>

#include <cstring>

namespace {

uint64_t mix(uint64_t h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    return h ^ (h >> 33);
}

class ExpensiveHash final : public grasp::sdk::ScoringPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.test.expensive-hash")
            .name("expensive_hash")
            .vendor("Adaptive Grasp Planner tests")
            .version("1.0.0")
            .description(
                "Test fixture: a deterministic pseudo-random cost and verdict per candidate, flagged expensive.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC | GRASP_FLAG_EXPENSIVE)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "salt": {"type": "integer", "default": 0},
    "scale": {"type": "number", "minimum": 0, "default": 1},
    "discard_percent": {"type": "integer", "minimum": 0, "maximum": 100, "default": 30}
  },
  "additionalProperties": false
})schema");

    ExpensiveHash(const grasp::sdk::Host&, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        salt_ = config.get<int64_t>("salt", 0);
        scale_ = config.get<double>("scale", 1.0);
        discard_percent_ = config.get<int64_t>("discard_percent", 30);
    }

    void score(const grasp_scoring_context&, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            uint64_t h = mix(static_cast<uint64_t>(salt_));
            for (double value : candidates[i].pose.position) {
                uint64_t bits = 0;
                std::memcpy(&bits, &value, sizeof bits);
                h = mix(h ^ bits);
            }
            output.costs[i] = scale_ * static_cast<double>(h % 10000) / 10000.0;
            output.verdicts[i] = static_cast<int64_t>((h >> 20) % 100) < discard_percent_ ? 16 : GRASP_VERDICT_KEEP;
            if (output.emit_detail) {
                const double salt = static_cast<double>(salt_);
                output.emit_detail(output.detail_data, i, "expensive_hash_salt", &salt, 1);
            }
        }
    }

    const char* describe_verdict(int32_t verdict) const override { return verdict == 16 ? "hashed out" : nullptr; }

private:
    int64_t salt_ = 0;
    double scale_ = 1.0;
    int64_t discard_percent_ = 30;
};

}  // namespace

GRASP_EXPORT_PLUGINS(ExpensiveHash)
