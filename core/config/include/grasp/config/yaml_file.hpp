// Reading YAML with locations: parse errors and node positions become SourceLocations (1-based).
#pragma once

#include <grasp/util/diagnostic.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace grasp::config {

enum class DuplicateKeys {
    refuse,          // a key given twice in one map is an error here
    caller_reports,  // the caller reads every map itself and reports them among its other findings (datasets)
};

// Parses `text`; a syntax error, a second document or (by default) a repeated key throws InputError at its line
// and column in `file`.
YAML::Node parse_yaml(const std::string& text, const std::filesystem::path& file,
                      DuplicateKeys duplicates = DuplicateKeys::refuse);

// Reads and parses `file`; an unreadable file throws InputError naming it.
YAML::Node load_yaml_file(const std::filesystem::path& file);

SourceLocation location_of(const YAML::Node& node, const std::filesystem::path& file);

// Reads a whole file; throws InputError naming it when it cannot.
std::string read_text_file(const std::filesystem::path& file);

// Scalars as the YAML core schema reads them, strictly: the whole scalar must be the number, plain (unquoted).
bool parse_double(const YAML::Node& node, double& value);
bool parse_integer(const YAML::Node& node, long long& value);
bool parse_double(std::string_view scalar, bool plain, double& value);
bool parse_integer(std::string_view scalar, bool plain, long long& value);

}  // namespace grasp::config
