// suction: grasp candidates for a vacuum cup (docs/domain.md §3): surface points approached along the inward normal,
// the lip's seal, the cup body's clearance and the vacuum's hold on the object's weight (suction_sampler.hpp).
// Candidates carry the registry's suction_cup parameters and their quality as extra keys.
#include "suction_sampler.hpp"

#include <grasp/sdk/plugin.hpp>

#include <cmath>
#include <cstdio>

namespace {

grasp::sdk::Error config_error(const std::string& message) {
    return grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, message);
}

class Suction final : public grasp::sdk::SynthesisPlugin {
public:
    static constexpr grasp::sdk::Metadata metadata{
        "org.adaptive-grasp.synthesis.suction",
        "suction",
        "Adaptive Grasp Planner",
        "1.0.0",
        "Suction grasps: the cup's lip sealed on the surface within its compliance, the body clear along the "
        "approach, and the vacuum holding the object's weight against pull-off, sliding, bending and twisting.",
        "Apache-2.0",
        "",
        GRASP_FLAG_DETERMINISTIC,
        R"schema({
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
})schema"};

    Suction(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        settings_.object_mass_kg = config.get<double>("object_mass_kg", 0.2);
        settings_.safety_factor = config.get<double>("safety_factor", 2.0);
        settings_.lip_points = config.get<int>("lip_points", 24);
        settings_.turns = config.get<int>("turns", 1);
        if (json.contains("gravity")) {
            const auto g = config.require<std::vector<double>>("gravity");
            if (g.size() != 3 || !(Eigen::Vector3d(g[0], g[1], g[2]).norm() > 0.0)) {
                throw config_error("gravity: expected a non-zero [x, y, z]");
            }
            settings_.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
        }
        samples_per_candidate_ = config.get<uint64_t>("max_samples_per_candidate", 200);
        method_type_ = config.get<int>("method_type", 4);
        default_max_ = config.get<uint64_t>("default_max_candidates", 100);
        if (!(settings_.object_mass_kg > 0.0)) throw config_error("object_mass_kg: must be above 0");
        if (!(settings_.safety_factor >= 1.0)) throw config_error("safety_factor: must be at least 1");
        if (settings_.lip_points < 6) throw config_error("lip_points: must be at least 6");
        if (settings_.turns < 1) throw config_error("turns: must be at least 1");
        if (samples_per_candidate_ < 1) throw config_error("max_samples_per_candidate: must be at least 1");
        if (method_type_ < 0) throw config_error("method_type: a registry number (>= 0)");
        if (default_max_ < 1) throw config_error("default_max_candidates: must be at least 1");
    }

    void synthesize(const grasp_synthesis_request& request, const grasp::sdk::CandidateSink& output) override {
        host_.throw_if_cancelled();
        const suction::Sampler sampler = sampler_for(request);
        const uint64_t wanted = request.max_candidates ? request.max_candidates : default_max_;
        const uint64_t budget = wanted * samples_per_candidate_;
        std::mt19937_64 random(request.seed);
        std::vector<suction::Grasp> grasps;
        uint64_t emitted = 0;
        uint64_t samples = 0;
        for (; samples < budget && emitted < wanted; ++samples) {
            if (samples % 32 == 0) {
                host_.throw_if_cancelled();
                host_.progress(static_cast<double>(emitted) / static_cast<double>(wanted), "sampling seals");
            }
            grasps.clear();
            sampler.sample(random, request.min_quality, grasps);
            for (const suction::Grasp& g : grasps) {
                if (emitted == wanted) break;
                emit(output, sampler.cup(), g);
                ++emitted;
            }
        }
        host_.progress(1.0, "sampling seals");
        char summary[160];
        std::snprintf(summary, sizeof summary, "%llu candidates from %llu surface samples; the vacuum holds %.1f N",
                      static_cast<unsigned long long>(emitted), static_cast<unsigned long long>(samples),
                      sampler.holding_force());
        host_.info(summary);
        if (emitted < wanted) {
            host_.warn("stopped after " + std::to_string(samples) + " surface samples (max_samples_per_candidate " +
                       std::to_string(samples_per_candidate_) + "): the cup seals or holds in few places");
        }
    }

private:
    suction::Sampler sampler_for(const grasp_synthesis_request& request) const {
        grasp::sdk::MeshCopy mesh = grasp::sdk::copy_mesh(request.object_model);
        suction::Cup cup;
        try {
            cup = suction::cup_from_json(grasp::sdk::gripper_description(request));
        } catch (const std::invalid_argument& e) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_ARGUMENT, std::string("gripper: ") + e.what());
        }
        try {
            return suction::Sampler(std::move(mesh.vertices), std::move(mesh.triangles), std::move(cup), settings_);
        } catch (const std::invalid_argument& e) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_ARGUMENT, e.what());
        }
    }

    void emit(const grasp::sdk::CandidateSink& output, const suction::Cup& cup, const suction::Grasp& g) const {
        // The registry's suction_cup layout: the cup's radius (an oval's: of the circle of the same area) and the
        // approach distance.
        const std::vector<double> parameters{0.5 * std::sqrt(cup.lip_length_m * cup.lip_width_m),
                                             cup.approach_distance_m};
        const std::string extra =
            nlohmann::json{{"quality", g.quality}, {"seal", g.seal}, {"load_margin", g.load_margin}}.dump();
        grasp_candidate candidate{};
        candidate.struct_size = sizeof(grasp_candidate);
        candidate.method_type = method_type_;
        candidate.gripper_type = 3;
        candidate.parent_frame_id = "";
        candidate.pose = {{g.position.x(), g.position.y(), g.position.z()},
                          {g.orientation.x(), g.orientation.y(), g.orientation.z(), g.orientation.w()}};
        candidate.gripper_parameters = parameters.data();
        candidate.gripper_parameter_count = parameters.size();
        candidate.extra_json = extra.c_str();
        output.emit(candidate);
    }

    grasp::sdk::Host host_;
    suction::Settings settings_;
    uint64_t samples_per_candidate_ = 200;
    int method_type_ = 4;
    uint64_t default_max_ = 100;
};

}  // namespace

GRASP_EXPORT_PLUGINS(Suction)
