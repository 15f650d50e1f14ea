#include <grasp/dataset/candidate_json.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/geometry/pose_json.hpp>

namespace grasp::dataset {

nlohmann::json to_json(const Candidate& c) {
    nlohmann::json out = geometry::pose_to_json(c.pose);
    out["id"] = c.id;
    out["method"] = c.method_type;
    out["gripper"] = c.gripper_type;
    out["parameters"] = c.gripper_parameters;
    out["dofs"] = c.dofs;
    out["parent_frame_id"] = c.parent_frame_id;
    nlohmann::json extras = nlohmann::json::object();
    const std::filesystem::path file = c.source.file ? *c.source.file : std::filesystem::path();
    for (const ExtraKey& extra : c.extras) {
        extras[extra.section.empty() ? extra.key : extra.section + "/" + extra.key] =
            config::yaml_to_json(extra.value, file).json;
    }
    if (!extras.empty()) out["extras"] = std::move(extras);
    return out;
}

}  // namespace grasp::dataset
