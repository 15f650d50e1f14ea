// surface_sampler: area-uniform points on the object's surface, each giving a candidate whose approach axis (TCP z)
// points into the surface along the face normal, at a stand-off, turned about the approach axis in equal steps.
// It checks nothing about the gripper: it is the reference synthesis plugin and a seed for post-processing, not
// a grasp planner (the antipodal and suction samplers are).
#include <grasp/geometry/mesh_surface.hpp>
#include <grasp/sdk/synthesis.hpp>

#include <cmath>
#include <numbers>

namespace {

class SurfaceSampler final : public grasp::sdk::SamplingSynthesisPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.synthesis.surface-sampler")
            .name("surface_sampler")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description("Area-uniform surface samples approached along the inward face normal (no gripper checks).")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "standoff": {"type": "number", "minimum": 0, "default": 0,
                 "description": "metres between the surface point and the TCP, along the outward normal"},
    "turns": {"type": "integer", "minimum": 1, "maximum": 360, "default": 1,
              "description": "candidates per surface point, turned about the approach axis by 360/turns degrees"},
    "method_type": {"type": "integer", "minimum": 0, "default": 5},
    "gripper_type": {"type": "integer", "minimum": 0, "default": 3},
    "gripper_parameters": {"type": "array", "items": {"type": "number"}, "default": [0.01, 0.05]},
    "default_max_candidates": {"type": "integer", "minimum": 1, "default": 100}
  },
  "additionalProperties": false
})schema");

    // Every sample gives candidates, so the loop needs no budget.
    SurfaceSampler(const grasp::sdk::Host& host, const nlohmann::json& json) :
        SamplingSynthesisPlugin(host, json, grasp::sdk::registry::method::surface_sampler,
                                {"sampling the surface", 0, ""}) {
        const grasp::sdk::Config config(json);
        standoff_ = config.require<double>("standoff");
        turns_ = config.require<int>("turns");
        gripper_type_ = config.require<int32_t>("gripper_type");
        gripper_parameters_ = config.require<std::vector<double>>("gripper_parameters");
        if (!(standoff_ >= 0.0) || !std::isfinite(standoff_)) {
            throw grasp::sdk::config_error("standoff: must be a finite distance ≥ 0");
        }
        if (turns_ < 1 || turns_ > 360) throw grasp::sdk::config_error("turns: must be in [1, 360]");
        if (gripper_type_ < 0) throw grasp::sdk::config_error("gripper_type: a registry number (≥ 0)");
    }

private:
    class Request final : public RequestSampler {
    public:
        Request(grasp::geometry::MeshSurface surface, const SurfaceSampler& plugin) :
            surface_(std::move(surface)), standoff_(plugin.standoff_), turns_(plugin.turns_) {
            draft_.method_type = plugin.method_type();
            draft_.gripper_type = plugin.gripper_type_;
            draft_.gripper_parameters = plugin.gripper_parameters_;
        }

        void sample(std::mt19937_64& random, double, grasp::sdk::CandidateEmitter& output) override {
            const grasp::geometry::SurfacePoint at = surface_.sample(random);
            const double first_turn = std::uniform_real_distribution<double>(0.0, 2.0 * std::numbers::pi)(random);
            draft_.position = at.point + standoff_ * at.normal;
            for (int turn = 0; turn < turns_ && output.wants_more(); ++turn) {
                const double angle = first_turn + 2.0 * std::numbers::pi * turn / turns_;
                draft_.orientation = Eigen::Quaterniond(grasp::sdk::frame_about_axis(-at.normal, angle)).normalized();
                output.emit(draft_);
            }
        }

    private:
        grasp::geometry::MeshSurface surface_;
        double standoff_;
        int turns_;
        grasp::sdk::CandidateDraft draft_;
    };

    std::unique_ptr<RequestSampler> start(const grasp_synthesis_request& request) override {
        const grasp::sdk::MeshCopy mesh = grasp::sdk::copy_mesh(request.object_model);
        return std::make_unique<Request>(grasp::geometry::MeshSurface(mesh.vertices, mesh.triangles), *this);
    }

    double standoff_ = 0.0;
    int turns_ = 1;
    int32_t gripper_type_ = grasp::sdk::registry::gripper::suction_cup;
    std::vector<double> gripper_parameters_;
};

}  // namespace

GRASP_EXPORT_PLUGINS(SurfaceSampler)
