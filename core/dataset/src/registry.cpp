#include <grasp/dataset/registry.hpp>

#include <grasp/config/yaml_file.hpp>

namespace grasp::dataset {

namespace {

class RegistryReader {
public:
    explicit RegistryReader(const std::filesystem::path& file) : file_(file) {}

    // Fills `methods` and `grippers` from the file.
    void read(std::map<int, MethodType>& methods, std::map<int, GripperType>& grippers) {
        const YAML::Node root = config::load_yaml_file(file_);
        if (!root.IsMap()) fail(root, "", "a registry is a map with method_types and gripper_types");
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
            } else {
                fail(entry.first, section, "unknown section (expected method_types or gripper_types)");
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
        GripperType type{id, text(node, "name", key, true), text(node, "description", key, false), {}, false, {}};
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
        if (const YAML::Node extra = node["extra_parameters"]) {
            if (!extra.IsScalar() || (extra.Scalar() != "true" && extra.Scalar() != "false")) {
                fail(extra, key + "/extra_parameters", "expected true or false");
            }
            type.extra_parameters = extra.Scalar() == "true";
        }
        return type;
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
    RegistryReader(file).read(registry.methods_, registry.grippers_);
    return registry;
}

void Registry::merge(const Registry& other) {
    for (const auto& [id, type] : other.methods_) methods_[id] = type;
    for (const auto& [id, type] : other.grippers_) grippers_[id] = type;
}

const MethodType* Registry::method(int id) const {
    auto it = methods_.find(id);
    return it == methods_.end() ? nullptr : &it->second;
}

const GripperType* Registry::gripper(int id) const {
    auto it = grippers_.find(id);
    return it == grippers_.end() ? nullptr : &it->second;
}

std::optional<std::size_t> Registry::parameter_index(int gripper_type, const std::string& name) const {
    const GripperType* type = gripper(gripper_type);
    if (!type) return std::nullopt;
    for (std::size_t i = 0; i < type->parameters.size(); ++i) {
        if (type->parameters[i].name == name) return i;
    }
    return std::nullopt;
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
    }
    return diagnostics;
}

}  // namespace grasp::dataset
