// antipodal: grasp candidates for a parallel-jaw gripper (docs/domain.md §3): antipodal contact pairs by ray casting,
// friction cones, ε, the stroke, and collision-free approaches about each grasp axis (antipodal_sampler.hpp).
// Candidates carry the gripper's parameters in the registry's layout and their quality as an extra key.
#include "antipodal_sampler.hpp"

#include <grasp/sdk/synthesis.hpp>

namespace {

class Antipodal final : public grasp::sdk::SamplingSynthesisPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.synthesis.antipodal")
            .name("antipodal")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description(
                "Antipodal grasps for parallel-jaw grippers: contact pairs by ray casting, friction cones, "
                "Ferrari-Canny "
                "epsilon, stroke, and finger and palm collision along the approach and the closing motion.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC)
            .config_schema(R"schema({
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
    "collision_grid": {"type": "integer", "minimum": 1, "maximum": 9, "default": 3,
                       "description": "closing rays a side of each pad; the approach's sweeps are exact"},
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
})schema");

    Antipodal(const grasp::sdk::Host& host, const nlohmann::json& json) :
        SamplingSynthesisPlugin(host, json, grasp::sdk::registry::method::antipodal_sampler,
                                {"sampling contact pairs", 200, "the gripper fits this object in few places"}) {
        const grasp::sdk::Config config(json);
        settings_.contact.friction = config.require<double>("friction");
        settings_.contact.cone_edges = config.require<int>("cone_edges");
        settings_.contact.torsion_m = config.require<double>("torsion_m");
        settings_.approach_samples = config.require<int>("approach_samples");
        settings_.clearance_m = config.require<double>("clearance_m");
        settings_.contact_tolerance_m = config.require<double>("contact_tolerance_m");
        settings_.collision_grid = config.require<int>("collision_grid");
        settings_.torque_scale_m = config.require<double>("torque_scale_m");
        settings_.robust_samples = config.require<int>("robust_samples");
        if (!(settings_.contact.friction > 0.0)) throw grasp::sdk::config_error("friction: must be above 0");
        if (settings_.contact.cone_edges < 3) throw grasp::sdk::config_error("cone_edges: must be at least 3");
        if (!(settings_.contact.torsion_m > 0.0)) throw grasp::sdk::config_error("torsion_m: must be above 0");
        if (settings_.approach_samples < 1) throw grasp::sdk::config_error("approach_samples: must be at least 1");
        if (settings_.clearance_m < 0 || settings_.contact_tolerance_m < 0 || settings_.torque_scale_m < 0) {
            throw grasp::sdk::config_error("clearance_m, contact_tolerance_m, torque_scale_m: must be >= 0");
        }
        if (settings_.collision_grid < 1) throw grasp::sdk::config_error("collision_grid: must be at least 1");
        if (settings_.robust_samples < 0) throw grasp::sdk::config_error("robust_samples: must be >= 0");
    }

private:
    // Contact pairs on one request's object; each surface sample's grasps become candidates in the registry's
    // layout for the gripper's type, with their quality as extra keys.
    class Request final : public RequestSampler {
    public:
        Request(antipodal::Sampler sampler, int32_t method_type) : sampler_(std::move(sampler)) {
            draft_.method_type = method_type;
            draft_.gripper_type = sampler_.gripper().gripper_type;
        }

        void sample(std::mt19937_64& random, double min_quality, grasp::sdk::CandidateEmitter& output) override {
            grasps_.clear();
            evaluation_.verdicts.clear();
            sampler_.sample(random, min_quality, grasps_, evaluation_);
            for (const antipodal::Grasp& g : grasps_) {
                if (!output.wants_more()) break;
                fill(g);
                output.emit(draft_);
            }
        }

        std::string summary() const override {
            return " (" + std::to_string(evaluation_.pairs) + " contact pairs in closure checked)";
        }

    private:
        void fill(const antipodal::Grasp& g) {
            namespace registry = grasp::sdk::registry;
            const antipodal::ParallelJaw& gripper = sampler_.gripper();
            draft_.position = g.position;
            draft_.orientation = g.orientation;
            if (gripper.gripper_type == registry::gripper::parallel_two_finger) {
                namespace p = registry::parallel_two_finger;
                draft_.gripper_parameters.assign(p::count, 0.0);
                draft_.gripper_parameters[p::force] = gripper.force_n;
                draft_.gripper_parameters[p::velocity] = gripper.velocity_mps;
                draft_.gripper_parameters[p::pre_grasp_width] = g.pre_grasp_width;
                draft_.gripper_parameters[p::grasp_width] = g.width;
                draft_.gripper_parameters[p::release_width] = g.release_width;
                draft_.gripper_parameters[p::grasping_model] = gripper.grasping_model;
            } else {
                namespace p = registry::pneumatic_two_finger;
                draft_.gripper_parameters.assign(p::count, 0.0);
                draft_.gripper_parameters[p::pre_grasp_width] = g.pre_grasp_width;
                draft_.gripper_parameters[p::grasp_width] = g.width;
                draft_.gripper_parameters[p::release_width] = g.release_width;
            }
            draft_.dofs.clear();
            if (const auto dof = gripper.dof_for_width(g.width)) draft_.dofs.push_back(*dof);
            draft_.extra_json =
                nlohmann::json{{"quality", g.quality}, {"epsilon", g.epsilon}, {"width", g.width}}.dump();
        }

        antipodal::Sampler sampler_;
        std::vector<antipodal::Grasp> grasps_;
        antipodal::Evaluation evaluation_;
        grasp::sdk::CandidateDraft draft_;
    };

    std::unique_ptr<RequestSampler> start(const grasp_synthesis_request& request) override {
        grasp::sdk::MeshCopy mesh = grasp::sdk::copy_mesh(request.object_model);
        antipodal::ParallelJaw gripper = read_gripper(request, antipodal::parallel_jaw_from_json);
        return std::make_unique<Request>(
            antipodal::Sampler(std::move(mesh.vertices), std::move(mesh.triangles), std::move(gripper), settings_),
            method_type());
    }

    antipodal::Settings settings_;
};

}  // namespace

GRASP_EXPORT_PLUGINS(Antipodal)
