// Isaac Sim's grasp files (format isaac_grasp 1.0, its Grasp Editor's and GraspDataGen's): per grasp the gripper frame
// in the object frame (position, orientation {w, xyz}), the finger joints at the grasp and before it (cspace), and a
// confidence, where 0 marks a failed grasp.
#include "format_io.hpp"
#include "frames.hpp"
#include "json_fields.hpp"
#include "postures.hpp"

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/util/atomic_file.hpp>

namespace grasp::interop {

dataset::Dataset read_isaac_grasp(const std::filesystem::path& file, Conversion& conversion) {
    const YAML::Node yaml = config::load_yaml_file(file);
    const JsonFields fields(file, config::yaml_to_json(yaml, file));
    const nlohmann::json& root = fields.root();
    if (!root.is_object()) fields.refuse("", "an isaac_grasp file is a map with format, format_version and grasps");
    if (fields.text(fields.member(root, "", "format"), "/format") != "isaac_grasp") {
        fields.refuse("/format", "expected isaac_grasp");
    }
    const nlohmann::json& version = fields.member(root, "", "format_version");
    if (!(version == 1.0 || version == "1.0")) fields.refuse("/format_version", "this reader knows version 1.0");
    if (root.contains("object_file") && !conversion.object) {
        conversion.object =
            ObjectModel{fields.text(root["object_file"], "/object_file"),
                        root.contains("object_scale") ? fields.number(root["object_scale"], "/object_scale") : 1.0};
    }
    for (const auto& [key, value] : root.items()) {
        if (key != "format" && key != "format_version" && key != "object_file" && key != "object_scale" &&
            key != "grasps") {
            warn_not_kept(conversion, file, "isaac_grasp's " + key);
        }
    }
    const FormatFrame frame(convention_of(Format::isaac_grasp, conversion.registry), conversion);
    const nlohmann::json& grasps = fields.member(root, "", "grasps");
    if (!grasps.is_object()) fields.refuse("/grasps", "expected a map from grasp name to grasp");
    dataset::Dataset out;
    // In the file's order, which JSON's maps do not keep.
    for (const auto& entry : yaml["grasps"]) {
        const std::string name = entry.first.Scalar();
        const nlohmann::json& grasp = grasps.at(name);
        const std::string at = "/grasps/" + name;
        geometry::Pose posed;
        posed.position = fields.vector3(fields.member(grasp, at, "position"), at + "/position");
        const nlohmann::json& orientation = fields.member(grasp, at, "orientation");
        const Eigen::Vector3d xyz =
            fields.vector3(fields.member(orientation, at + "/orientation", "xyz"), at + "/orientation/xyz");
        const Eigen::Quaterniond q(fields.number_member(orientation, at + "/orientation", "w"), xyz.x(), xyz.y(),
                                   xyz.z());
        const auto unit = geometry::unit_quaternion(q);
        if (!unit) fields.refuse(at + "/orientation", "a zero quaternion is no rotation");
        posed.orientation = *unit;
        ImportedGrasp imported;
        imported.tcp = frame.to_tcp(posed);
        if (grasp.contains("confidence")) imported.quality = fields.number(grasp["confidence"], at + "/confidence");
        const auto joints = [&](const char* key) {
            if (!grasp.contains(key)) return std::vector<double>();
            const std::string here = at + "/" + key;
            const nlohmann::json& cspace = grasp[key];
            if (!cspace.is_object()) fields.refuse(here, "expected a map from joint name to position");
            NamedPositions posture;
            for (const auto& [joint, position] : cspace.items())
                posture.emplace_back(joint, fields.number(position, here + "/" + joint));
            return dofs_of(posture, conversion.gripper, fields, here);
        };
        imported.dofs = joints("cspace_position");
        imported.pre_grasp_width = pre_grasp_width_of(joints("pregrasp_cspace_position"), conversion.gripper);
        for (const auto& [key, value] : grasp.items()) {
            if (key == "bite_point" || key == "pregrasp_bite_point")
                warn_not_kept(conversion, file, "isaac_grasp's " + key);
        }
        out.candidates.push_back(imported_candidate(out.candidates.size(), imported, conversion));
    }
    return out;
}

void write_isaac_grasp(const std::filesystem::path& file, const dataset::Dataset& dataset, Conversion& conversion) {
    using Json = nlohmann::ordered_json;  // the grasps in the dataset's order
    const FormatFrame frame(convention_of(Format::isaac_grasp, conversion.registry), conversion);
    Json root = {{"format", "isaac_grasp"}, {"format_version", 1.0}};
    if (conversion.object) {
        root["object_file"] = conversion.object->file;
        root["object_scale"] = conversion.object->scale;
    }
    Json grasps = Json::object();
    for (const dataset::Candidate& c : dataset.candidates) {
        const geometry::Pose posed = frame.from_tcp(c.pose);
        const Eigen::Quaterniond& q = posed.orientation;
        const auto cspace = [&](const std::vector<double>& values) {
            Json positions = Json::object();
            for (std::size_t i = 0; i < values.size(); ++i)
                positions[dof_joint_name(conversion.gripper, i)] = values[i];
            return positions;
        };
        Json grasp = {{"confidence",
                       value_or_default(conversion, file, c.id, quality_of(c), 1.0, "quality (Isaac's confidence)")},
                      {"position", {posed.position.x(), posed.position.y(), posed.position.z()}},
                      {"orientation", {{"w", q.w()}, {"xyz", {q.x(), q.y(), q.z()}}}}};
        if (!c.dofs.empty()) grasp["cspace_position"] = cspace(c.dofs);
        if (const auto opened = pre_grasp_dof(c, conversion, file, "no pregrasp_cspace_position"))
            grasp["pregrasp_cspace_position"] = cspace({*opened});
        grasps[c.id] = std::move(grasp);
        if (!c.parent_frame_id.empty())
            warn_dropped(conversion, file, Format::isaac_grasp, "parent frames (poses are written relative to them)");
    }
    root["grasps"] = std::move(grasps);
    if (dataset.candidates.size() > 0 && conversion.gripper.dof_joints.size() < dataset.candidates[0].dofs.size()) {
        conversion.warnings.push_back(
            {Severity::warning,
             {file, 0, 0},
             "",
             "the registry names fewer DOF joints than the candidates have DOFs: the rest are called dof_<n>"});
    }
    warn_dropped(conversion, file, Format::isaac_grasp, "method types or gripper parameters");
    write_file_atomically(file, config::json_to_yaml(root));
}

}  // namespace grasp::interop
