// moveit_msgs/Grasp (moveit_msgs/msg/Grasp.msg) as ROS 2 writes messages in YAML, or as JSON: a file holds
// {grasps: [Grasp, ...]}, and the reader also takes one Grasp, a list of them, or Pickup's possible_grasps.
// grasp_pose is the end effector's parent link (the gripper's base frame) in header.frame_id, where an empty frame is
// the object's, as the dataset's empty parent_frame_id is. The approach and retreat run along the TCP's approach
// axis, given in the grasp's own frame; postures name the registry's DOF joints.
#include "format_io.hpp"
#include "frames.hpp"
#include "json_fields.hpp"
#include "postures.hpp"

#include <grasp/config/yaml_file.hpp>
#include <grasp/util/json_text.hpp>
#include <grasp/util/atomic_file.hpp>

namespace grasp::interop {

namespace {

using nlohmann::json;

constexpr double default_approach_m = 0.1;  // MoveIt Grasps' usual approach and retreat distance

json duration(double seconds) {
    const auto whole = static_cast<int64_t>(seconds);
    return {{"sec", whole},
            {"nanosec", static_cast<int64_t>(std::llround((seconds - static_cast<double>(whole)) * 1e9))}};
}

json header(const std::string& frame) { return {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", frame}}; }

json posture(const Gripper& gripper, const std::vector<double>& positions, double seconds) {
    json names = json::array();
    for (std::size_t i = 0; i < positions.size(); ++i) names.push_back(dof_joint_name(gripper, i));
    json points = json::array();
    if (!positions.empty()) {
        points.push_back({{"positions", positions},
                          {"velocities", json::array()},
                          {"accelerations", json::array()},
                          {"effort", json::array()},
                          {"time_from_start", duration(seconds)}});
    }
    return {{"header", header("")}, {"joint_names", names}, {"points", points}};
}

json translation(const std::string& frame, const Eigen::Vector3d& direction, double distance) {
    return {
        {"direction",
         {{"header", header(frame)}, {"vector", {{"x", direction.x()}, {"y", direction.y()}, {"z", direction.z()}}}}},
        {"desired_distance", distance},
        {"min_distance", distance / 2}};
}

// The positions of the last point of a posture, in the order of the gripper's DOF joints (or the file's, when the
// registry names none).
std::vector<double> positions_of(const JsonFields& fields, const json& grasp, const std::string& at, const char* key,
                                 const Gripper& gripper) {
    if (!grasp.contains(key)) return {};
    const std::string here = at + "/" + key;
    const json& names = fields.member(grasp[key], here, "joint_names");
    const json& points = fields.member(grasp[key], here, "points");
    if (!names.is_array()) fields.refuse(here + "/joint_names", "expected a list of joint names");
    if (!points.is_array()) fields.refuse(here + "/points", "expected a list of trajectory points");
    if (points.empty()) return {};
    const std::string last = here + "/points/" + std::to_string(points.size() - 1);
    const json& positions = fields.member(points.back(), last, "positions");
    if (!positions.is_array() || positions.size() != names.size()) {
        fields.refuse(last + "/positions",
                      "expected a position for each of the " + std::to_string(names.size()) + " joints");
    }
    NamedPositions posture;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        posture.emplace_back(fields.text(names[i], here + "/joint_names/" + std::to_string(i)),
                             fields.number(positions[i], last + "/positions/" + std::to_string(i)));
    }
    return dofs_of(posture, gripper, fields, here + "/joint_names");
}

dataset::Candidate read_grasp(const JsonFields& fields, const json& grasp, const std::string& at,
                              const FormatFrame& frame, std::size_t index, Conversion& conversion) {
    const json& stamped = fields.member(grasp, at, "grasp_pose");
    const json& pose = fields.member(stamped, at + "/grasp_pose", "pose");
    const std::string pose_at = at + "/grasp_pose/pose";
    const json& position = fields.member(pose, pose_at, "position");
    const json& orientation = fields.member(pose, pose_at, "orientation");
    geometry::Pose posed;
    posed.position = {fields.number_member(position, pose_at + "/position", "x"),
                      fields.number_member(position, pose_at + "/position", "y"),
                      fields.number_member(position, pose_at + "/position", "z")};
    const std::string q_at = pose_at + "/orientation";
    const auto unit = geometry::unit_quaternion(
        Eigen::Quaterniond(fields.number_member(orientation, q_at, "w"), fields.number_member(orientation, q_at, "x"),
                           fields.number_member(orientation, q_at, "y"), fields.number_member(orientation, q_at, "z")));
    if (!unit) fields.refuse(q_at, "a zero quaternion is no rotation");
    posed.orientation = *unit;
    ImportedGrasp imported;
    imported.tcp = frame.to_tcp(posed);
    if (grasp.contains("grasp_quality"))
        imported.quality = fields.number(grasp["grasp_quality"], at + "/grasp_quality");
    imported.dofs = positions_of(fields, grasp, at, "grasp_posture", conversion.gripper);
    imported.pre_grasp_width = pre_grasp_width_of(
        positions_of(fields, grasp, at, "pre_grasp_posture", conversion.gripper), conversion.gripper);
    dataset::Candidate c = imported_candidate(index, imported, conversion);
    const json& frame_id =
        stamped.contains("header") && stamped["header"].contains("frame_id") ? stamped["header"]["frame_id"] : json("");
    c.parent_frame_id = fields.text(frame_id, at + "/grasp_pose/header/frame_id");
    if (grasp.contains("pre_grasp_approach")) {
        const json& approach = grasp["pre_grasp_approach"];
        if (approach.contains("desired_distance")) {
            set_extra_number(c, "approach_distance",
                             fields.number(approach["desired_distance"], at + "/pre_grasp_approach/desired_distance"));
        }
    }
    return c;
}

}  // namespace

dataset::Dataset read_moveit_msgs(const std::filesystem::path& file, Format format, Conversion& conversion) {
    config::LocatedJson located;
    if (format == Format::moveit_json) {
        const std::string text = config::read_text_file(file);
        std::string why;
        std::optional<json> parsed = parse_json(text, &why);
        if (!parsed) refuse(file, "", why);
        located.json = std::move(*parsed);
    } else {
        located = config::yaml_to_json(config::load_yaml_file(file), file);
    }
    const JsonFields fields(file, std::move(located));
    const json& root = fields.root();
    std::string list_at;
    const json* list = nullptr;
    json single;
    if (root.is_array()) {
        list = &root;
    } else if (root.is_object() && (root.contains("grasps") || root.contains("possible_grasps"))) {
        list_at = root.contains("grasps") ? "/grasps" : "/possible_grasps";
        list = &root[list_at.substr(1)];
        if (!list->is_array()) fields.refuse(list_at, "expected a list of moveit_msgs/Grasp");
    } else if (root.is_object() && root.contains("grasp_pose")) {
        single = json::array({root});
        list = &single;
    } else {
        fields.refuse("", "expected a moveit_msgs/Grasp, a list of them, or {grasps: [...]}");
    }
    const FormatFrame frame(convention_of(format, conversion.registry), conversion);
    dataset::Dataset out;
    for (std::size_t i = 0; i < list->size(); ++i) {
        const std::string at = list == &single ? "" : list_at + "/" + std::to_string(i);
        out.candidates.push_back(read_grasp(fields, (*list)[i], at, frame, i, conversion));
    }
    return out;
}

void write_moveit_msgs(const std::filesystem::path& file, Format format, const dataset::Dataset& dataset,
                       Conversion& conversion) {
    const FormatFrame frame(convention_of(format, conversion.registry), conversion);
    json grasps = json::array();
    for (const dataset::Candidate& c : dataset.candidates) {
        const geometry::Pose posed = frame.from_tcp(c.pose);
        const Eigen::Quaterniond& q = posed.orientation;
        std::optional<double> given_distance = parameter(c, conversion.registry, "approach_distance");
        if (!given_distance) given_distance = extra_number(c, "approach_distance");
        const double distance =
            value_or_default(conversion, file, c.id, given_distance, default_approach_m, "approach distance (m)");
        std::vector<double> pre_grasp = c.dofs;
        if (const auto opened = pre_grasp_dof(c, conversion, file, "pre_grasp_posture is the grasp's"))
            pre_grasp[0] = *opened;
        const double quality =
            value_or_default(conversion, file, c.id, quality_of(c), 0.0, "quality (moveit's grasp_quality)");
        const Eigen::Vector3d approach = frame.approach_of(c.pose);
        json grasp = {
            {"id", c.id},
            {"pre_grasp_posture", posture(conversion.gripper, pre_grasp, 0.5)},
            {"grasp_posture", posture(conversion.gripper, c.dofs, 1.0)},
            {"grasp_pose",
             {{"header", header(c.parent_frame_id)},
              {"pose",
               {{"position", {{"x", posed.position.x()}, {"y", posed.position.y()}, {"z", posed.position.z()}}},
                {"orientation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}}}}},
            {"grasp_quality", quality},
            {"pre_grasp_approach", translation(c.parent_frame_id, approach, distance)},
            {"post_grasp_retreat", translation(c.parent_frame_id, -approach, distance)},
            {"post_place_retreat", translation(c.parent_frame_id, -approach, distance)},
            {"max_contact_force", parameter(c, conversion.registry, "force").value_or(0.0)},
            {"allowed_touch_objects", json::array()}};
        grasps.push_back(std::move(grasp));
    }
    warn_dropped(conversion, file, format, "method types or gripper parameters but the force");
    const json root = {{"grasps", grasps}};
    write_file_atomically(file, format == Format::moveit_json ? root.dump(2) + "\n" : config::json_to_yaml(root));
}

}  // namespace grasp::interop
