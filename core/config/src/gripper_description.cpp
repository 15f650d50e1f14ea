#include <grasp/config/gripper_description.hpp>
#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>

#include <stdexcept>

namespace grasp::config {

namespace {

// The SDK's readers throw "key: message", the key as a path ("palm/depth_m").
template <typename Read>
auto parsed(const std::filesystem::path& file, const LocatedJson& located, const Read& read) {
    try {
        return read(located.json);
    } catch (const std::invalid_argument& error) {
        const std::string text = error.what();
        const auto colon = text.find(": ");
        const std::string key = colon == std::string::npos ? "" : text.substr(0, colon);
        const auto at = located.locations.find(key.empty() ? "" : "/" + key);
        const SourceLocation where = at != located.locations.end() ? at->second : SourceLocation{file, 1, 1};
        throw InputError({{Severity::error, where, key, colon == std::string::npos ? text : text.substr(colon + 2)}});
    }
}

}  // namespace

GripperModel read_gripper_description(const std::filesystem::path& file) {
    const LocatedJson located = yaml_to_json(load_yaml_file(file), file);
    const nlohmann::json& json = located.json;
    if (json.is_object() && json.contains("gripper_type") &&
        json["gripper_type"] == sdk::registry::gripper::suction_cup) {
        return parsed(file, located, sdk::suction_cup_from_json);
    }
    return parsed(file, located, sdk::parallel_jaw_from_json);
}

nlohmann::json to_json(const GripperModel& gripper) {
    return std::visit([](const auto& model) { return sdk::to_json(model); }, gripper);
}

}  // namespace grasp::config
