// cog_distance and cobb_distance (thesis §4.2.3–4.2.4, docs/domain.md §7): the distance from the candidate to a point
// of the object, divided by the weight; farther than distance_threshold is discarded. The point is - cog_distance: the
// object model's centre of mass (a solid of uniform density) when the request has a model,
//   the object frame's origin otherwise;
// - cobb_distance: the centre of the model's axis-aligned bounding box in the object frame (a model is required).
#include <grasp/sdk/scoring.hpp>

#include <array>

namespace {

using grasp::sdk::Error;

Eigen::Vector3d vertex(const grasp_mesh_view& mesh, uint32_t index) {
    const auto* bytes =
        reinterpret_cast<const unsigned char*>(mesh.vertices) + static_cast<std::size_t>(index) * mesh.vertex_stride;
    const auto* xyz = reinterpret_cast<const float*>(bytes);
    return {xyz[0], xyz[1], xyz[2]};
}

// The model's vertices are in its own frame ("" is the object's); this maps them into the object frame.
Eigen::Isometry3d model_in_object(const grasp_scoring_context& context, const grasp_mesh_view& mesh) {
    if (mesh.frame_id == nullptr || mesh.frame_id[0] == '\0' || std::strcmp(mesh.frame_id, "object") == 0) {
        return Eigen::Isometry3d::Identity();
    }
    const auto frame = grasp::sdk::frame_in_world(context, mesh.frame_id);
    if (!frame)
        throw Error(GRASP_ERROR_INVALID_ARGUMENT,
                    std::string("the model's frame '") + mesh.frame_id + "' is not in the request");
    return grasp::sdk::to_isometry(context.object_in_world).inverse() * *frame;
}

void check_mesh(const grasp_mesh_view& mesh) {
    if (mesh.vertices == nullptr || mesh.vertex_count == 0 || mesh.vertex_stride < 3 * sizeof(float)) {
        throw Error(GRASP_ERROR_INVALID_ARGUMENT, "the object model has no vertices");
    }
    for (uint64_t t = 0; t < mesh.triangle_count * 3; ++t) {
        if (mesh.triangles[t] >= mesh.vertex_count)
            throw Error(GRASP_ERROR_INVALID_ARGUMENT, "a model triangle names a missing vertex");
    }
}

// Centre of mass of the solid the mesh bounds (signed tetrahedra from the origin); for a mesh that encloses no
// volume (open, or flat) the area-weighted centre of its surface.
Eigen::Vector3d centre_of_mass(const grasp_mesh_view& mesh) {
    Eigen::Vector3d volume_moment = Eigen::Vector3d::Zero(), area_moment = Eigen::Vector3d::Zero();
    double volume = 0.0, area = 0.0;
    for (uint64_t t = 0; t < mesh.triangle_count; ++t) {
        const Eigen::Vector3d a = vertex(mesh, mesh.triangles[3 * t]), b = vertex(mesh, mesh.triangles[3 * t + 1]),
                              c = vertex(mesh, mesh.triangles[3 * t + 2]);
        const double v = a.dot(b.cross(c)) / 6.0;
        volume += v;
        volume_moment += v * (a + b + c) / 4.0;
        const double s = 0.5 * (b - a).cross(c - a).norm();
        area += s;
        area_moment += s * (a + b + c) / 3.0;
    }
    if (std::abs(volume) > 1e-12) return volume_moment / volume;
    if (area > 0.0) return area_moment / area;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();  // no triangles: the vertices' mean
    for (uint64_t v = 0; v < mesh.vertex_count; ++v) sum += vertex(mesh, static_cast<uint32_t>(v));
    return sum / static_cast<double>(mesh.vertex_count);
}

Eigen::Vector3d bounding_box_centre(const grasp_mesh_view& mesh, const Eigen::Isometry3d& to_object) {
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
    for (uint64_t v = 0; v < mesh.vertex_count; ++v) {
        const Eigen::Vector3d p = to_object * vertex(mesh, static_cast<uint32_t>(v));
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    return (low + high) / 2.0;
}

// Distance from the candidate to `reference_` (in the object frame), which `prepare` sets per request.
class ObjectPointDistance : public grasp::sdk::MetricScorer {
public:
    ObjectPointDistance(const nlohmann::json& json, const char* reason) : MetricScorer(json, reason) {}

protected:
    Eigen::Vector3d reference_in_world_ = Eigen::Vector3d::Zero();

private:
    double metric(const grasp_scoring_context&, const Eigen::Isometry3d& candidate) const override {
        return (candidate.translation() - reference_in_world_).norm();
    }
};

class CogDistance final : public ObjectPointDistance {
public:
    static constexpr auto metadata = grasp::sdk::Metadata()
                                         .id("org.adaptive-grasp.scoring.cog-distance")
                                         .name("cog_distance")
                                         .vendor("Adaptive Grasp Planner")
                                         .version("1.0.0")
                                         .description(
                                             "Distance from the candidate to the object's centre of mass (the model's, "
                                             "else the object frame's origin).")
                                         .license("Apache-2.0")
                                         .flags(GRASP_FLAG_DETERMINISTIC)
                                         .config_schema(grasp::sdk::distance_metric_schema);

    CogDistance(const grasp::sdk::Host&, const nlohmann::json& json) :
        ObjectPointDistance(json, "farther from the centre of mass than distance_threshold") {}

    void prepare(const grasp_scoring_context& context) override {
        const Eigen::Isometry3d object = grasp::sdk::to_isometry(context.object_in_world);
        Eigen::Vector3d in_object = Eigen::Vector3d::Zero();
        if (context.object_model != nullptr) {
            check_mesh(*context.object_model);
            in_object = model_in_object(context, *context.object_model) * centre_of_mass(*context.object_model);
        }
        reference_in_world_ = object * in_object;
    }
};

class CobbDistance final : public ObjectPointDistance {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.scoring.cobb-distance")
            .name("cobb_distance")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description(
                "Distance from the candidate to the centre of the object model's bounding box (in the object frame).")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC)
            .config_schema(grasp::sdk::distance_metric_schema);

    CobbDistance(const grasp::sdk::Host&, const nlohmann::json& json) :
        ObjectPointDistance(json, "farther from the bounding box centre than distance_threshold") {}

    void prepare(const grasp_scoring_context& context) override {
        if (context.object_model == nullptr) {
            throw Error(GRASP_ERROR_INVALID_ARGUMENT, "cobb_distance needs the object model in the request (--model)");
        }
        check_mesh(*context.object_model);
        reference_in_world_ =
            grasp::sdk::to_isometry(context.object_in_world) *
            bounding_box_centre(*context.object_model, model_in_object(context, *context.object_model));
    }
};

}  // namespace

GRASP_EXPORT_PLUGINS(CogDistance, CobbDistance)
