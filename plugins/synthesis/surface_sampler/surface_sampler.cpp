// surface_sampler: area-uniform points on the object's surface, each giving a candidate whose approach axis (TCP z)
// points into the surface along the face normal, at a stand-off, turned about the approach axis in equal steps.
// It checks nothing about the gripper: it is the reference synthesis plugin and a seed for post-processing, not
// a grasp planner (the antipodal and suction samplers are).
#include <grasp/sdk/plugin.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace {

class SurfaceSampler final : public grasp::sdk::SynthesisPlugin {
public:
    static constexpr grasp::sdk::Metadata metadata{
        "org.adaptive-grasp.synthesis.surface-sampler",
        "surface_sampler",
        "Adaptive Grasp Planner",
        "1.0.0",
        "Area-uniform surface samples approached along the inward face normal (no gripper checks).",
        "Apache-2.0",
        "",
        GRASP_FLAG_DETERMINISTIC,
        R"schema({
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
})schema"};

    SurfaceSampler(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        standoff_ = config.get<double>("standoff", 0.0);
        turns_ = config.get<int>("turns", 1);
        method_type_ = config.get<int>("method_type", 5);
        gripper_type_ = config.get<int>("gripper_type", 3);
        gripper_parameters_ = config.get<std::vector<double>>("gripper_parameters", {0.01, 0.05});
        default_max_ = config.get<uint64_t>("default_max_candidates", 100);
        if (!(standoff_ >= 0.0) || !std::isfinite(standoff_)) fail("standoff: must be a finite distance ≥ 0");
        if (turns_ < 1 || turns_ > 360) fail("turns: must be in [1, 360]");
        if (method_type_ < 0 || gripper_type_ < 0) fail("method_type and gripper_type must be registry numbers (≥ 0)");
        if (default_max_ < 1) fail("default_max_candidates: must be at least 1");
    }

    void synthesize(const grasp_synthesis_request& request, const grasp::sdk::CandidateSink& output) override {
        host_.throw_if_cancelled();
        const grasp_mesh_view* mesh = request.object_model;
        if (mesh == nullptr || mesh->triangle_count == 0 || mesh->vertices == nullptr || mesh->triangles == nullptr) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_ARGUMENT, "the object model has no triangles");
        }
        const std::vector<double> cumulative = cumulative_areas(*mesh);
        if (cumulative.empty() || !(cumulative.back() > 0.0)) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_ARGUMENT, "the object model has no surface area");
        }
        const uint64_t wanted = request.max_candidates ? request.max_candidates : default_max_;
        std::mt19937_64 random(request.seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (uint64_t made = 0; made < wanted;) {
            if (made % 256 == 0) {
                host_.throw_if_cancelled();
                host_.progress(static_cast<double>(made) / static_cast<double>(wanted), "sampling the surface");
            }
            const double pick = unit(random) * cumulative.back();
            const auto face = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) -
                                                       cumulative.begin());
            const auto [a, b, c] = corners(*mesh, std::min(face, cumulative.size() - 1));
            double u = unit(random);
            double v = unit(random);
            if (u + v > 1.0) {
                u = 1.0 - u;
                v = 1.0 - v;
            }
            const Eigen::Vector3d point = a + u * (b - a) + v * (c - a);
            const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
            const double first_turn = unit(random) * 2.0 * std::numbers::pi;
            for (int turn = 0; turn < turns_ && made < wanted; ++turn, ++made) {
                const double angle = first_turn + 2.0 * std::numbers::pi * turn / turns_;
                emit(output, point + standoff_ * normal, approach_orientation(-normal, angle));
            }
        }
        host_.progress(1.0, "sampling the surface");
    }

private:
    [[noreturn]] static void fail(const std::string& message) {
        throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, message);
    }

    static Eigen::Vector3d vertex(const grasp_mesh_view& mesh, uint32_t index) {
        if (index >= mesh.vertex_count) {
            throw grasp::sdk::Error(
                GRASP_ERROR_INVALID_ARGUMENT,
                "a triangle refers to vertex " + std::to_string(index) + " of " + std::to_string(mesh.vertex_count));
        }
        const auto* p = reinterpret_cast<const float*>(reinterpret_cast<const unsigned char*>(mesh.vertices) +
                                                       index * mesh.vertex_stride);
        return {p[0], p[1], p[2]};
    }

    static std::array<Eigen::Vector3d, 3> corners(const grasp_mesh_view& mesh, std::size_t face) {
        const uint32_t* t = mesh.triangles + 3 * face;
        return {vertex(mesh, t[0]), vertex(mesh, t[1]), vertex(mesh, t[2])};
    }

    // Running sums of the triangle areas; non-finite (broken) triangles count as zero.
    static std::vector<double> cumulative_areas(const grasp_mesh_view& mesh) {
        std::vector<double> sums(mesh.triangle_count);
        double total = 0.0;
        for (std::size_t f = 0; f < sums.size(); ++f) {
            const auto [a, b, c] = corners(mesh, f);
            const double area = 0.5 * (b - a).cross(c - a).norm();
            total += std::isfinite(area) ? area : 0.0;
            sums[f] = total;
        }
        return sums;
    }

    // TCP z along `approach`, TCP x turned by `angle` about it from a fixed reference direction.
    static Eigen::Quaterniond approach_orientation(const Eigen::Vector3d& approach, double angle) {
        const Eigen::Vector3d z = approach.normalized();
        const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        const Eigen::Vector3d x0 = (helper - helper.dot(z) * z).normalized();
        const Eigen::Vector3d x = Eigen::AngleAxisd(angle, z) * x0;
        Eigen::Matrix3d r;
        r.col(0) = x;
        r.col(1) = z.cross(x);
        r.col(2) = z;
        return Eigen::Quaterniond(r).normalized();
    }

    void emit(const grasp::sdk::CandidateSink& output, const Eigen::Vector3d& position,
              const Eigen::Quaterniond& orientation) const {
        grasp_candidate candidate{};
        candidate.struct_size = sizeof(grasp_candidate);
        candidate.method_type = method_type_;
        candidate.gripper_type = gripper_type_;
        candidate.parent_frame_id = "";
        candidate.pose = {{position.x(), position.y(), position.z()},
                          {orientation.x(), orientation.y(), orientation.z(), orientation.w()}};
        candidate.gripper_parameters = gripper_parameters_.data();
        candidate.gripper_parameter_count = gripper_parameters_.size();
        output.emit(candidate);
    }

    grasp::sdk::Host host_;
    double standoff_ = 0.0;
    int turns_ = 1;
    int method_type_ = 5;
    int gripper_type_ = 3;
    std::vector<double> gripper_parameters_;
    uint64_t default_max_ = 100;
};

}  // namespace

GRASP_EXPORT_PLUGINS(SurfaceSampler)
