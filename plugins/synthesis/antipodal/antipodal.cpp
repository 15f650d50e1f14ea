// antipodal: grasp candidates for a parallel-jaw gripper (docs/domain.md §3): antipodal contact pairs by ray casting,
// friction cones, ε, the stroke, and collision-free approaches about each grasp axis (antipodal_sampler.hpp).
// Candidates carry the gripper's parameters in the registry's layout and their quality as an extra key.
#include "antipodal_sampler.hpp"

#include <grasp/sdk/plugin.hpp>

#include <cmath>
#include <cstdio>

namespace {

grasp::sdk::Error config_error(const std::string& message) {
    return grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, message);
}

class Antipodal final : public grasp::sdk::SynthesisPlugin {
public:
    static constexpr grasp::sdk::Metadata metadata{
        "org.adaptive-grasp.synthesis.antipodal",
        "antipodal",
        "Adaptive Grasp Planner",
        "1.0.0",
        "Antipodal grasps for parallel-jaw grippers: contact pairs by ray casting, friction cones, Ferrari-Canny "
        "epsilon, stroke, and finger and palm collision along the approach and the closing motion.",
        "Apache-2.0",
        "",
        GRASP_FLAG_DETERMINISTIC,
        R"schema({
  "type": "object",
  "properties": {
    "friction": {"type": "number", "exclusiveMinimum": 0, "maximum": 2, "default": 0.5, "description": "Coulomb mu of pad and object"},
    "cone_edges": {"type": "integer", "minimum": 3, "maximum": 32, "default": 8},
    "torsion_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.05, "default": 0.005,
                  "description": "soft-finger torsion: the contact patch's effective radius"},
    "approach_samples": {"type": "integer", "minimum": 1, "maximum": 72, "default": 8,
                         "description": "approach directions about each grasp axis"},
    "clearance_m": {"type": "number", "minimum": 0, "maximum": 0.05, "default": 0.002},
    "contact_tolerance_m": {"type": "number", "minimum": 0, "maximum": 0.01, "default": 0.001},
    "collision_grid": {"type": "integer", "minimum": 1, "maximum": 9, "default": 3},
    "torque_scale_m": {"type": "number", "minimum": 0, "maximum": 10, "default": 0,
                       "description": "epsilon's characteristic length; 0: the object's radius"},
    "robust_samples": {"type": "integer", "minimum": 0, "maximum": 1000, "default": 0,
                       "description": "> 0: quality is the probability of force closure under this many noisy samples"},
    "max_samples_per_candidate": {"type": "integer", "minimum": 1, "maximum": 100000, "default": 200,
                                  "description": "surface samples allowed per requested candidate before giving up"},
    "method_type": {"type": "integer", "minimum": 0, "default": 3},
    "default_max_candidates": {"type": "integer", "minimum": 1, "default": 100}
  },
  "additionalProperties": false
})schema"};

    Antipodal(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        settings_.contact.friction = config.get<double>("friction", 0.5);
        settings_.contact.cone_edges = config.get<int>("cone_edges", 8);
        settings_.contact.torsion_m = config.get<double>("torsion_m", 0.005);
        settings_.approach_samples = config.get<int>("approach_samples", 8);
        settings_.clearance_m = config.get<double>("clearance_m", 0.002);
        settings_.contact_tolerance_m = config.get<double>("contact_tolerance_m", 0.001);
        settings_.collision_grid = config.get<int>("collision_grid", 3);
        settings_.torque_scale_m = config.get<double>("torque_scale_m", 0.0);
        settings_.robust_samples = config.get<int>("robust_samples", 0);
        samples_per_candidate_ = config.get<uint64_t>("max_samples_per_candidate", 200);
        method_type_ = config.get<int>("method_type", 3);
        default_max_ = config.get<uint64_t>("default_max_candidates", 100);
        if (!(settings_.contact.friction > 0.0)) throw config_error("friction: must be above 0");
        if (settings_.contact.cone_edges < 3) throw config_error("cone_edges: must be at least 3");
        if (!(settings_.contact.torsion_m > 0.0)) throw config_error("torsion_m: must be above 0");
        if (settings_.approach_samples < 1) throw config_error("approach_samples: must be at least 1");
        if (settings_.clearance_m < 0 || settings_.contact_tolerance_m < 0 || settings_.torque_scale_m < 0) {
            throw config_error("clearance_m, contact_tolerance_m, torque_scale_m: must be >= 0");
        }
        if (settings_.collision_grid < 1) throw config_error("collision_grid: must be at least 1");
        if (settings_.robust_samples < 0) throw config_error("robust_samples: must be >= 0");
        if (samples_per_candidate_ < 1) throw config_error("max_samples_per_candidate: must be at least 1");
        if (method_type_ < 0) throw config_error("method_type: a registry number (>= 0)");
        if (default_max_ < 1) throw config_error("default_max_candidates: must be at least 1");
    }

    void synthesize(const grasp_synthesis_request& request, const grasp::sdk::CandidateSink& output) override {
        host_.throw_if_cancelled();
        const antipodal::Sampler sampler = sampler_for(request);
        const uint64_t wanted = request.max_candidates ? request.max_candidates : default_max_;
        const uint64_t budget = wanted * samples_per_candidate_;
        std::mt19937_64 random(request.seed);
        std::vector<antipodal::Grasp> grasps;
        antipodal::Evaluation evaluation;
        uint64_t emitted = 0;
        uint64_t samples = 0;
        for (; samples < budget && emitted < wanted; ++samples) {
            if (samples % 32 == 0) {
                host_.throw_if_cancelled();
                host_.progress(static_cast<double>(emitted) / static_cast<double>(wanted), "sampling contact pairs");
            }
            grasps.clear();
            evaluation.verdicts.clear();
            sampler.sample(random, request.min_quality, grasps, evaluation);
            for (const antipodal::Grasp& g : grasps) {
                if (emitted == wanted) break;
                emit(output, sampler.gripper(), g);
                ++emitted;
            }
        }
        host_.progress(1.0, "sampling contact pairs");
        char summary[200];
        std::snprintf(
            summary, sizeof summary, "%llu candidates from %llu surface samples (%d contact pairs in closure checked)",
            static_cast<unsigned long long>(emitted), static_cast<unsigned long long>(samples), evaluation.pairs);
        host_.info(summary);
        if (emitted < wanted) {
            host_.warn("stopped after " + std::to_string(samples) + " surface samples (max_samples_per_candidate " +
                       std::to_string(samples_per_candidate_) + "): the gripper fits this object in few places");
        }
    }

private:
    antipodal::Sampler sampler_for(const grasp_synthesis_request& request) const {
        grasp::sdk::MeshCopy mesh = grasp::sdk::copy_mesh(request.object_model);
        antipodal::ParallelJaw gripper;
        try {
            gripper = antipodal::parallel_jaw_from_json(grasp::sdk::gripper_description(request));
        } catch (const std::invalid_argument& e) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_ARGUMENT, std::string("gripper: ") + e.what());
        }
        try {
            return antipodal::Sampler(std::move(mesh.vertices), std::move(mesh.triangles), std::move(gripper),
                                      settings_);
        } catch (const std::invalid_argument& e) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_ARGUMENT, e.what());
        }
    }

    void emit(const grasp::sdk::CandidateSink& output, const antipodal::ParallelJaw& gripper,
              const antipodal::Grasp& g) const {
        std::vector<double> parameters;
        if (gripper.gripper_type == 1) {
            parameters = {gripper.force_n, gripper.velocity_mps, g.pre_grasp_width,
                          g.width,         g.release_width,      gripper.grasping_model};
        } else {
            parameters = {g.pre_grasp_width, g.width, g.release_width};
        }
        std::vector<double> dofs;
        if (gripper.finger_joint) {
            const double closed_share =
                1.0 - (g.width - gripper.stroke_min_m) / (gripper.stroke_max_m - gripper.stroke_min_m);
            dofs.push_back(gripper.finger_joint->first +
                           closed_share * (gripper.finger_joint->second - gripper.finger_joint->first));
        }
        const std::string extra =
            nlohmann::json{{"quality", g.quality}, {"epsilon", g.epsilon}, {"width", g.width}}.dump();
        grasp_candidate candidate{};
        candidate.struct_size = sizeof(grasp_candidate);
        candidate.method_type = method_type_;
        candidate.gripper_type = gripper.gripper_type;
        candidate.parent_frame_id = "";
        candidate.pose = {{g.position.x(), g.position.y(), g.position.z()},
                          {g.orientation.x(), g.orientation.y(), g.orientation.z(), g.orientation.w()}};
        candidate.gripper_parameters = parameters.data();
        candidate.gripper_parameter_count = parameters.size();
        candidate.dofs = dofs.empty() ? nullptr : dofs.data();
        candidate.dof_count = dofs.size();
        candidate.extra_json = extra.c_str();
        output.emit(candidate);
    }

    grasp::sdk::Host host_;
    antipodal::Settings settings_;
    uint64_t samples_per_candidate_ = 200;
    int method_type_ = 3;
    uint64_t default_max_ = 100;
};

}  // namespace

GRASP_EXPORT_PLUGINS(Antipodal)
