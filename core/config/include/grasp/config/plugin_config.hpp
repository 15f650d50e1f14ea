// A plugin's configuration as users write it (a YAML map inside a pipeline, cascade or daemon file), turned into the
// JSON the ABI passes, and checked against the plugin's schema with file, line and key in every message.
#pragma once

#include <grasp/util/diagnostic.hpp>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>

namespace grasp::config {

struct LocatedJson {
    nlohmann::json json;
    std::map<std::string, SourceLocation> locations;  // by JSON pointer ("" is the node itself)
};

// Plain scalars follow the YAML core schema (null, true/false, integers, floats); quoted scalars are strings.
LocatedJson yaml_to_json(const YAML::Node& node, const std::filesystem::path& file);

// Converts `node` and validates it against `schema`; errors name `key_prefix` + the offending key.
// Throws InputError with every violation.
nlohmann::json checked_plugin_config(const YAML::Node& node, const std::filesystem::path& file,
                                     const std::string& key_prefix, const nlohmann::json& schema);

// A plugin configuration written back as YAML (block maps, flow lists, strings quoted so that they stay strings),
// for the GUI's localisation window and grasp convert; yaml_to_json of the result gives `value` again.
std::string json_to_yaml(const nlohmann::json& value);
// The same in the order the members were added: a file whose order means something (Isaac's grasps).
std::string json_to_yaml(const nlohmann::ordered_json& value);

}  // namespace grasp::config
