#include <grasp/dataset/registry.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/section.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/geometry/pose_json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace grasp::dataset {

namespace {

using config::Section;

// "+x", "-y", "z": a unit axis of a frame; nothing (and an error) for anything else.
std::optional<Eigen::Vector3d> axis(Section& s, const std::string& key) {
    const YAML::Node node = s.take(key);
    if (!node || node.IsNull()) return std::nullopt;
    const std::string spelt = node.IsScalar() ? node.Scalar() : "";
    const bool negative = !spelt.empty() && spelt[0] == '-';
    const std::string letter = !spelt.empty() && (spelt[0] == '-' || spelt[0] == '+') ? spelt.substr(1) : spelt;
    if (letter != "x" && letter != "y" && letter != "z") {
        s.error(node, key, "expected an axis: +x, -x, +y, -y, +z or -z");
        return std::nullopt;
    }
    Eigen::Vector3d unit = Eigen::Vector3d::Zero();
    unit[letter[0] - 'x'] = negative ? -1.0 : 1.0;
    return unit;
}

// A type's number: a whole number from 0, the key of its entry.
std::optional<int> type_number(Section& types, const std::string& name, const YAML::Node& value) {
    long long id = 0;
    if (!config::parse_integer(name, true, id) || id < 0 || id > std::numeric_limits<int>::max()) {
        types.error(value, name, "expected a type number");
        return std::nullopt;
    }
    return static_cast<int>(id);
}

MethodType read_method(int id, Section s) {
    s.require("name");
    MethodType type{id, s.text("name"), s.text("description")};
    s.finish("name, description");
    return type;
}

TcpFrame read_tcp(Section s) {
    TcpFrame tcp;
    if (const auto approach = axis(s, "approach")) tcp.approach = *approach;
    const YAML::Node closing_node = s.node()["closing"];
    tcp.closing = axis(s, "closing");
    if (tcp.closing && std::abs(tcp.closing->dot(tcp.approach)) > 0.0) {
        s.error(closing_node, "closing", "must be perpendicular to approach");
    }
    if (const YAML::Node in_base = s.take("in_base"); in_base && !in_base.IsNull()) {
        try {
            tcp.in_base = geometry::pose_from_json(config::yaml_to_json(in_base, {}).json, "in_base");
        } catch (const geometry::PoseError& e) {
            s.error(in_base, e.key(), e.problem() + " (expected [x, y, z, qx, qy, qz, qw], metres)");
        }
    }
    s.finish("approach, closing, in_base");
    return tcp;
}

GripperType read_gripper(int id, Section s) {
    s.require("name");
    GripperType type{id, s.text("name"), s.text("description"), {}, false, {}, {}};
    for (const auto& [at, item] : s.items("parameters", "parameters ({name, unit} each)")) {
        if (!item.IsMap()) {
            s.error(item, at, "expected {name, unit}");
            continue;
        }
        Section parameter = s.nested(item, at);
        parameter.require("name");
        type.parameters.push_back({parameter.text("name"), parameter.text("unit")});
        parameter.finish("name, unit");
    }
    type.extra_parameters = s.flag("extra_parameters", false);
    for (const auto& [at, item] : s.items("dof_joints", "URDF joint names")) {
        if (!item.IsScalar() || item.Scalar().empty()) {
            s.error(item, at, "expected a joint name");
            continue;
        }
        type.dof_joints.push_back(item.Scalar());
    }
    if (s.node()["tcp"]) type.tcp = read_tcp(s.section("tcp"));
    s.finish("name, description, parameters, extra_parameters, dof_joints, tcp");
    return type;
}

FormatConvention read_format(const std::string& name, Section s) {
    FormatConvention format;
    format.name = name;
    format.description = s.text("description");
    s.require("posed_by");
    const YAML::Node posed_node = s.node()["posed_by"];
    const std::string posed = s.text("posed_by");
    if (posed == "gripper_base") {
        format.posed = FormatConvention::Posed::by_gripper_base;
    } else if (posed == "grasp_frame") {
        format.posed = FormatConvention::Posed::by_grasp_frame;
        s.require("approach");
        s.require("closing");
        const YAML::Node closing_node = s.node()["closing"];
        const auto approach = axis(s, "approach");
        const auto closing = axis(s, "closing");
        if (approach) format.approach = *approach;
        if (closing) format.closing = *closing;
        if (approach && closing && closing->dot(*approach) != 0.0) {
            s.error(closing_node, "closing", "must be perpendicular to approach");
        }
    } else if (posed_node && posed_node.IsScalar()) {
        s.error(posed_node, "posed_by", "expected gripper_base or grasp_frame, not '" + posed + "'");
    }
    if (const YAML::Node unit = s.take("length_unit_m"); unit && !unit.IsNull()) {
        if (!config::parse_double(unit, format.metres_per_unit) || !(format.metres_per_unit > 0.0) ||
            !std::isfinite(format.metres_per_unit)) {
            s.error(unit, "length_unit_m", "expected a positive number of metres (0.001 for millimetres)");
        }
    }
    s.finish("description, posed_by, approach, closing, length_unit_m");
    return format;
}

// Fills `methods`, `grippers` and `formats` from the file; every error of it at once.
void read_registry(const std::filesystem::path& file, std::map<int, MethodType>& methods,
                   std::map<int, GripperType>& grippers, std::map<std::string, FormatConvention>& formats) {
    const YAML::Node root = config::load_yaml_file(file);
    std::vector<Diagnostic> diagnostics;
    Section top(root, "", file, diagnostics);
    if (!top.valid()) {
        top.error(root, "", "a registry is a map with method_types, gripper_types and formats");
        config::throw_in_file_order(diagnostics);
    }
    const auto types = [&](const char* key, const auto& read) {
        Section section = top.section(key);
        for (const auto& [name, value] : section.entries()) {
            const std::optional<int> id = type_number(section, name, value);
            if (!value.IsMap()) {
                section.error(value, name, "expected a map with at least a name");
            } else if (id) {
                read(*id, section.section(name));
            }
        }
        section.finish("a type number for each type");
    };
    types("method_types", [&](int id, Section s) { methods[id] = read_method(id, std::move(s)); });
    types("gripper_types", [&](int id, Section s) { grippers[id] = read_gripper(id, std::move(s)); });
    Section conventions = top.section("formats");
    for (const auto& [name, value] : conventions.entries()) {
        if (!value.IsMap()) {
            conventions.error(value, name, "expected {posed_by, approach, closing, length_unit_m, description}");
            continue;
        }
        formats[name] = read_format(name, conventions.section(name));
    }
    conventions.finish("a name for each format");
    top.finish("method_types, gripper_types, formats");
    config::throw_in_file_order(diagnostics);
}

}  // namespace

Registry Registry::load(const std::filesystem::path& file) {
    Registry registry;
    read_registry(file, registry.methods_, registry.grippers_, registry.formats_);
    return registry;
}

void Registry::merge(const Registry& other) {
    for (const auto& [id, type] : other.methods_) methods_[id] = type;
    for (const auto& [id, type] : other.grippers_) grippers_[id] = type;
    for (const auto& [name, format] : other.formats_) formats_[name] = format;
}

const MethodType* Registry::method(int id) const {
    auto it = methods_.find(id);
    return it == methods_.end() ? nullptr : &it->second;
}

const GripperType* Registry::gripper(int id) const {
    auto it = grippers_.find(id);
    return it == grippers_.end() ? nullptr : &it->second;
}

const FormatConvention* Registry::format(const std::string& name) const {
    auto it = formats_.find(name);
    return it == formats_.end() ? nullptr : &it->second;
}

std::optional<std::size_t> Registry::parameter_index(int gripper_type, const std::string& name) const {
    const GripperType* type = gripper(gripper_type);
    if (!type) return std::nullopt;
    for (std::size_t i = 0; i < type->parameters.size(); ++i) {
        if (type->parameters[i].name == name) return i;
    }
    return std::nullopt;
}

std::optional<double> parameter(const Candidate& candidate, const Registry& registry, const std::string& name) {
    const auto index = registry.parameter_index(candidate.gripper_type, name);
    if (!index || *index >= candidate.gripper_parameters.size()) return std::nullopt;
    return candidate.gripper_parameters[*index];
}

void set_parameter(Candidate& candidate, const Registry& registry, const std::string& name, double value) {
    const auto index = registry.parameter_index(candidate.gripper_type, name);
    if (!index) return;
    if (candidate.gripper_parameters.size() <= *index) candidate.gripper_parameters.resize(*index + 1, 0.0);
    candidate.gripper_parameters[*index] = value;
}

std::vector<Diagnostic> validate_against_registry(const Dataset& dataset, const Registry& registry) {
    std::vector<Diagnostic> diagnostics;
    for (const Candidate& c : dataset.candidates) {
        auto report = [&](const std::string& key, const std::string& message) {
            diagnostics.push_back({Severity::error, c.source.location(), c.id + "/" + key, message});
        };
        if (!registry.method(c.method_type)) {
            report("method/type", std::to_string(c.method_type) + " is not a method type of the registry");
        }
        const GripperType* gripper = registry.gripper(c.gripper_type);
        if (!gripper) {
            report("gripper/type", std::to_string(c.gripper_type) + " is not a gripper type of the registry");
            continue;
        }
        const std::size_t expected = gripper->parameters.size();
        const std::size_t given = c.gripper_parameters.size();
        if (given < expected || (given > expected && !gripper->extra_parameters)) {
            std::string layout;
            for (const GripperParameter& p : gripper->parameters) layout += (layout.empty() ? "" : ", ") + p.name;
            report("gripper/parameters", "gripper type " + std::to_string(c.gripper_type) + " (" + gripper->name +
                                             ") takes " + std::to_string(expected) + " parameters [" + layout +
                                             "], got " + std::to_string(given));
        }
        if (!gripper->dof_joints.empty() && c.dofs.size() > gripper->dof_joints.size()) {
            report("gripper/DOFs", "gripper type " + std::to_string(c.gripper_type) + " (" + gripper->name + ") has " +
                                       std::to_string(gripper->dof_joints.size()) + " DOF(s), got " +
                                       std::to_string(c.dofs.size()));
        }
    }
    return diagnostics;
}

}  // namespace grasp::dataset
