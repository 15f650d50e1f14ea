#include <grasp/dataset/candidate_json.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/geometry/pose_json.hpp>

#include <cmath>

namespace grasp::dataset {

namespace {

nlohmann::json standard_fields(const geometry::Pose& pose, const std::string& id, int method, int gripper,
                               const double* parameters, std::size_t parameter_count, const double* dofs,
                               std::size_t dof_count, const std::string& parent_frame_id) {
    nlohmann::json out = geometry::pose_to_json(pose);
    out["id"] = id;
    out["method"] = method;
    out["gripper"] = gripper;
    out["parameters"] = std::vector<double>(parameters, parameters + parameter_count);
    out["dofs"] = std::vector<double>(dofs, dofs + dof_count);
    out["parent_frame_id"] = parent_frame_id;
    return out;
}

}  // namespace

nlohmann::json to_json(const Candidate& c) {
    nlohmann::json out = standard_fields(c.pose, c.id, c.method_type, c.gripper_type, c.gripper_parameters.data(),
                                         c.gripper_parameters.size(), c.dofs.data(), c.dofs.size(), c.parent_frame_id);
    const std::optional<double> quality = quality_of(c);
    out["quality"] = quality ? nlohmann::json(*quality) : nlohmann::json();
    if (!c.extras.empty()) out["extras"] = extras_json(c.extras);
    return out;
}

nlohmann::json to_json(const grasp_candidate& view, std::size_t index) {
    nlohmann::json out =
        standard_fields(geometry::from_abi(view.pose), view.id ? view.id : candidate_id(index), view.method_type,
                        view.gripper_type, view.gripper_parameters, view.gripper_parameter_count, view.dofs,
                        view.dof_count, view.parent_frame_id ? view.parent_frame_id : "");
    nlohmann::json extras = view.extra_json && *view.extra_json ? nlohmann::json::parse(view.extra_json, nullptr, false)
                                                                : nlohmann::json::object();
    // quality_of's rule on the JSON form: the top-level `quality`, when it is a finite number.
    const auto quality = extras.is_object() ? extras.find("quality") : extras.end();
    out["quality"] = quality != extras.end() && quality->is_number() && std::isfinite(quality->get<double>())
                         ? *quality
                         : nlohmann::json();
    if (extras.is_object() && !extras.empty()) out["extras"] = std::move(extras);
    return out;
}

nlohmann::json extras_json(const std::vector<ExtraKey>& extras) {
    nlohmann::json object = nlohmann::json::object();
    for (const ExtraKey& extra : extras) {
        nlohmann::json value = config::yaml_to_json(extra.value, {}).json;
        if (extra.section.empty()) {
            object[extra.key] = std::move(value);
        } else {
            object[extra.section][extra.key] = std::move(value);
        }
    }
    return object;
}

}  // namespace grasp::dataset
