#include <grasp/dataset/registry.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/geometry/pose_json.hpp>

#include <algorithm>
#include <cmath>

namespace grasp::dataset {

namespace {

class RegistryReader {
public:
    explicit RegistryReader(const std::filesystem::path& file) : file_(file) {}

    // Fills `methods` and `grippers` from the file.
    void read(std::map<int, MethodType>& methods, std::map<int, GripperType>& grippers,
              std::map<std::string, FormatConvention>& formats) {
        const YAML::Node root = config::load_yaml_file(file_);
        if (!root.IsMap()) fail(root, "", "a registry is a map with method_types, gripper_types and formats");
        for (const auto& entry : root) {
            const std::string section = entry.first.Scalar();
            if (section == "method_types") {
                for_each_type(entry.second, section, [&](int id, const YAML::Node& node, const std::string& key) {
                    methods[id] = MethodType{id, text(node, "name", key, true), text(node, "description", key, false)};
                });
            } else if (section == "gripper_types") {
                for_each_type(entry.second, section, [&](int id, const YAML::Node& node, const std::string& key) {
                    grippers[id] = read_gripper(id, node, key);
                });
            } else if (section == "formats") {
                if (!entry.second.IsMap())
                    fail(entry.second, section, "expected a map from format name to its convention");
                for (const auto& format : entry.second) {
                    const std::string name = format.first.Scalar();
                    formats[name] = read_format(name, format.second, section + "/" + name);
                }
            } else {
                fail(entry.first, section, "unknown section (expected method_types, gripper_types or formats)");
            }
        }
    }

private:
    template <class Handler>
    void for_each_type(const YAML::Node& map, const std::string& section, Handler handle) {
        if (!map.IsMap()) fail(map, section, "expected a map from type number to its description");
        for (const auto& entry : map) {
            long long id = 0;
            const std::string key = section + "/" + entry.first.Scalar();
            if (!config::parse_integer(entry.first, id) || id < 0) fail(entry.first, key, "expected a type number");
            if (!entry.second.IsMap()) fail(entry.second, key, "expected a map with at least a name");
            handle(static_cast<int>(id), entry.second, key);
        }
    }

    GripperType read_gripper(int id, const YAML::Node& node, const std::string& key) {
        GripperType type{id, text(node, "name", key, true), text(node, "description", key, false), {}, false, {}, {}};
        if (const YAML::Node parameters = node["parameters"]) {
            if (!parameters.IsSequence()) fail(parameters, key + "/parameters", "expected a list");
            for (std::size_t i = 0; i < parameters.size(); ++i) {
                const std::string item_key = key + "/parameters/" + std::to_string(i);
                if (!parameters[i].IsMap()) fail(parameters[i], item_key, "expected {name, unit}");
                type.parameters.push_back(
                    {text(parameters[i], "name", item_key, true), text(parameters[i], "unit", item_key, false)});
            }
        }
        if (const YAML::Node joints = node["dof_joints"]) {
            if (!joints.IsSequence()) fail(joints, key + "/dof_joints", "expected a list of URDF joint names");
            for (std::size_t i = 0; i < joints.size(); ++i) {
                if (!joints[i].IsScalar() || joints[i].Scalar().empty()) {
                    fail(joints[i], key + "/dof_joints/" + std::to_string(i), "expected a joint name");
                }
                type.dof_joints.push_back(joints[i].Scalar());
            }
        }
        if (const YAML::Node tcp = node["tcp"]) type.tcp = read_tcp(tcp, key + "/tcp");
        if (const YAML::Node extra = node["extra_parameters"]) {
            if (!extra.IsScalar() || (extra.Scalar() != "true" && extra.Scalar() != "false")) {
                fail(extra, key + "/extra_parameters", "expected true or false");
            }
            type.extra_parameters = extra.Scalar() == "true";
        }
        return type;
    }

    TcpFrame read_tcp(const YAML::Node& node, const std::string& key) {
        only_keys(node, key, {"approach", "closing", "in_base"});
        TcpFrame tcp;
        if (const YAML::Node approach = node["approach"]) tcp.approach = axis(approach, key + "/approach");
        if (const YAML::Node closing = node["closing"]) tcp.closing = axis(closing, key + "/closing");
        if (tcp.closing && std::abs(tcp.closing->dot(tcp.approach)) > 0.0) {
            fail(node["closing"], key + "/closing", "must be perpendicular to approach");
        }
        if (const YAML::Node in_base = node["in_base"]) {
            try {
                tcp.in_base = geometry::pose_from_json(config::yaml_to_json(in_base, {}).json, key + "/in_base");
            } catch (const geometry::PoseError& e) {
                fail(in_base, e.key(), e.problem() + " (expected [x, y, z, qx, qy, qz, qw], metres)");
            }
        }
        return tcp;
    }

    FormatConvention read_format(const std::string& name, const YAML::Node& node, const std::string& key) {
        if (!node.IsMap()) fail(node, key, "expected {posed_by, approach, closing, length_unit_m, description}");
        only_keys(node, key, {"posed_by", "approach", "closing", "length_unit_m", "description"});
        FormatConvention format;
        format.name = name;
        format.description = text(node, "description", key, false);
        const std::string posed = text(node, "posed_by", key, true);
        if (posed == "gripper_base") {
            format.posed = FormatConvention::Posed::by_gripper_base;
        } else if (posed == "grasp_frame") {
            format.posed = FormatConvention::Posed::by_grasp_frame;
            format.approach = axis(required(node, "approach", key), key + "/approach");
            format.closing = axis(required(node, "closing", key), key + "/closing");
            if (format.closing.dot(format.approach) != 0.0) {
                fail(node["closing"], key + "/closing", "must be perpendicular to approach");
            }
        } else {
            fail(node["posed_by"], key + "/posed_by", "expected gripper_base or grasp_frame, not '" + posed + "'");
        }
        if (const YAML::Node unit = node["length_unit_m"]) {
            if (!config::parse_double(unit, format.metres_per_unit) || !(format.metres_per_unit > 0.0) ||
                !std::isfinite(format.metres_per_unit)) {
                fail(unit, key + "/length_unit_m", "expected a positive number of metres (0.001 for millimetres)");
            }
        }
        return format;
    }

    // "+x", "-y", "z": a unit axis of a frame.
    Eigen::Vector3d axis(const YAML::Node& node, const std::string& key) {
        const std::string spelt = node.IsScalar() ? node.Scalar() : "";
        const bool negative = !spelt.empty() && spelt[0] == '-';
        const std::string letter = !spelt.empty() && (spelt[0] == '-' || spelt[0] == '+') ? spelt.substr(1) : spelt;
        if (letter != "x" && letter != "y" && letter != "z")
            fail(node, key, "expected an axis: +x, -x, +y, -y, +z or -z");
        Eigen::Vector3d unit = Eigen::Vector3d::Zero();
        unit[letter[0] - 'x'] = negative ? -1.0 : 1.0;
        return unit;
    }

    YAML::Node required(const YAML::Node& node, const std::string& name, const std::string& key) {
        const YAML::Node value = node[name];
        if (!value) fail(node, key + "/" + name, "required key is missing");
        return value;
    }

    void only_keys(const YAML::Node& node, const std::string& key, std::initializer_list<const char*> known) {
        if (!node.IsMap()) fail(node, key, "expected a map");
        for (const auto& entry : node) {
            const std::string name = entry.first.Scalar();
            if (std::none_of(known.begin(), known.end(), [&](const char* k) { return name == k; })) {
                std::string list;
                for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
                fail(entry.first, key + "/" + name, "unknown key (expected " + list + ")");
            }
        }
    }

    std::string text(const YAML::Node& node, const std::string& name, const std::string& key, bool required) {
        const YAML::Node value = node[name];
        if (!value) {
            if (required) fail(node, key + "/" + name, "required key is missing");
            return "";
        }
        if (!value.IsScalar()) fail(value, key + "/" + name, "expected text");
        return value.Scalar();
    }

    [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message) {
        throw InputError({{Severity::error, config::location_of(node, file_), key, message}});
    }

    const std::filesystem::path& file_;
};

}  // namespace

Registry Registry::load(const std::filesystem::path& file) {
    Registry registry;
    RegistryReader(file).read(registry.methods_, registry.grippers_, registry.formats_);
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
