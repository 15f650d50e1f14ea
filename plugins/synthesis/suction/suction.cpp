// suction: grasp candidates for a vacuum cup (docs/domain.md §3): surface points approached along the inward normal,
// the lip's seal, the cup body's clearance and the vacuum's hold on the object's weight (suction_sampler.hpp).
// Candidates carry the registry's suction_cup parameters and their quality as extra keys.
#include "suction_sampler.hpp"

#include <grasp/sdk/synthesis.hpp>

#include <cmath>
#include <cstdio>

namespace {

class Suction final : public grasp::sdk::SamplingSynthesisPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.synthesis.suction")
            .name("suction")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description(
                "Suction grasps: the cup's lip sealed on the surface within its compliance, the body clear along the "
                "approach, and the vacuum holding the object's weight against pull-off, sliding, bending and twisting.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "object_mass_kg": {"type": "number", "exclusiveMinimum": 0, "maximum": 1000, "default": 0.2},
    "gravity": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
                "description": "gravity's direction in the object frame; absent: the worst of every direction"},
    "safety_factor": {"type": "number", "minimum": 1, "maximum": 20, "default": 2},
    "lip_points": {"type": "integer", "minimum": 6, "maximum": 360, "default": 24},
    "turns": {"type": "integer", "minimum": 1, "maximum": 36, "default": 1,
              "description": "lip orientations about the approach (an oval lip's long axis)"},
    "max_samples_per_candidate": {"type": "integer", "minimum": 1, "maximum": 100000, "default": 200},
    "method_type": {"type": "integer", "minimum": 0, "default": 4},
    "default_max_candidates": {"type": "integer", "minimum": 1, "default": 100}
  },
  "additionalProperties": false
})schema");

    Suction(const grasp::sdk::Host& host, const nlohmann::json& json) :
        SamplingSynthesisPlugin(host, json, grasp::sdk::registry::method::suction_sampler,
                                {"sampling seals", 200, "the cup seals or holds in few places"}) {
        const grasp::sdk::Config config(json);
        settings_.object_mass_kg = config.require<double>("object_mass_kg");
        settings_.safety_factor = config.require<double>("safety_factor");
        settings_.lip_points = config.require<int>("lip_points");
        settings_.turns = config.require<int>("turns");
        if (json.contains("gravity")) {
            const auto g = config.require<std::vector<double>>("gravity");
            if (g.size() != 3 || !(Eigen::Vector3d(g[0], g[1], g[2]).norm() > 0.0)) {
                throw grasp::sdk::config_error("gravity: expected a non-zero [x, y, z]");
            }
            settings_.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
        }
        if (!(settings_.object_mass_kg > 0.0)) throw grasp::sdk::config_error("object_mass_kg: must be above 0");
        if (!(settings_.safety_factor >= 1.0)) throw grasp::sdk::config_error("safety_factor: must be at least 1");
        if (settings_.lip_points < 6) throw grasp::sdk::config_error("lip_points: must be at least 6");
        if (settings_.turns < 1) throw grasp::sdk::config_error("turns: must be at least 1");
    }

private:
    // Seals on one request's object; each becomes a candidate in the registry's suction_cup layout: the cup's
    // radius (an oval's: of the circle of the same area) and the approach distance, with its quality as extra keys.
    class Request final : public RequestSampler {
    public:
        Request(suction::Sampler sampler, int32_t method_type) : sampler_(std::move(sampler)) {
            namespace registry = grasp::sdk::registry;
            const suction::Cup& cup = sampler_.cup();
            draft_.method_type = method_type;
            draft_.gripper_type = registry::gripper::suction_cup;
            draft_.gripper_parameters.assign(registry::suction_cup::count, 0.0);
            draft_.gripper_parameters[registry::suction_cup::cup_radius] =
                0.5 * std::sqrt(cup.lip_length_m * cup.lip_width_m);
            draft_.gripper_parameters[registry::suction_cup::approach_distance] = cup.approach_distance_m;
        }

        void sample(std::mt19937_64& random, double min_quality, grasp::sdk::CandidateEmitter& output) override {
            grasps_.clear();
            sampler_.sample(random, min_quality, grasps_);
            for (const suction::Grasp& g : grasps_) {
                if (!output.wants_more()) break;
                draft_.position = g.position;
                draft_.orientation = g.orientation;
                draft_.extra_json =
                    nlohmann::json{{"quality", g.quality}, {"seal", g.seal}, {"load_margin", g.load_margin}}.dump();
                output.emit(draft_);
            }
        }

        std::string summary() const override {
            char text[64];
            std::snprintf(text, sizeof text, "; the vacuum holds %.1f N", sampler_.holding_force());
            return text;
        }

    private:
        suction::Sampler sampler_;
        std::vector<suction::Grasp> grasps_;
        grasp::sdk::CandidateDraft draft_;
    };

    std::unique_ptr<RequestSampler> start(const grasp_synthesis_request& request) override {
        grasp::sdk::MeshCopy mesh = grasp::sdk::copy_mesh(request.object_model);
        suction::Cup cup = read_gripper(request, grasp::sdk::suction_cup_from_json);
        return std::make_unique<Request>(
            suction::Sampler(std::move(mesh.vertices), std::move(mesh.triangles), std::move(cup), settings_),
            method_type());
    }

    suction::Settings settings_;
};

}  // namespace

GRASP_EXPORT_PLUGINS(Suction)
