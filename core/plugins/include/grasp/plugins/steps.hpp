// A map of `<order>_<METHOD>` entries, each a plugin of one kind with its parameters: the shape of both the
// post-processing pipeline (Snippet 4.5) and the selection cascade (Snippet 4.11).
#pragma once

#include <grasp/plugins/catalog.hpp>
#include <grasp/plugins/instance.hpp>
#include <grasp/util/diagnostic.hpp>

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace grasp::plugins {

struct Step {
    long long order = 0;
    std::string method;       // "DISTANCE_FILTER", "cog_distance"
    std::string key;          // "pipeline/1_DISTANCE_FILTER", for messages
    SourceLocation location;  // of the step's key
    PluginDescription plugin;
    nlohmann::json config;  // checked against the plugin's schema
};

struct StepsSpec {
    std::string key_prefix;    // "pipeline/" or "" (for messages)
    std::string kind;          // "postprocessing", "scoring"
    std::string kind_label;    // "post-processing", "scoring"
    std::string method_label;  // "METHOD", "heuristic"
    std::string example;       // "1_DISTANCE_FILTER"
};

// Reads every entry of `map` (a YAML map from `file`): the order before the first '_' (a non-negative integer,
// each used once), the method after it (found by name among `spec.kind` plugins of `catalog`; an unknown one lists
// those available) and its parameters, checked against the plugin's schema. Returns the steps in integer order;
// every problem is appended to `diagnostics` with file, line and key.
std::vector<Step> read_steps(const YAML::Node& map, const std::filesystem::path& file, const StepsSpec& spec,
                             const Catalog& catalog, std::vector<Diagnostic>& diagnostics);

// Creates the step's plugin. A configuration the plugin refuses is bad input: an InputError at the step's key and
// line. Any other failure is the plugin's: a PluginError naming the step.
std::unique_ptr<PluginInstance> instantiate(const Step& step, HostOptions options);

}  // namespace grasp::plugins
