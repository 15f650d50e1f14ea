// A plugin configuration as the hosts read one: YAML (with its nesting and alias limits), then JSON, then the
// plugin's schema. Any input ends in a configuration or an InputError; nothing else may escape.
#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>

#include <string>

namespace {

const nlohmann::json schema = nlohmann::json::parse(R"({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1, "maximum": 1000},
    "count": {"type": "integer", "minimum": 0},
    "frame": {"type": "string", "enum": ["world", "object"]},
    "active": {"type": "boolean"},
    "leaf_sizes": {"type": "array", "items": {"type": "number"}, "minItems": 1, "maxItems": 3},
    "nested": {"type": "object", "properties": {"a": {"type": "array", "items": {"type": "object"}}},
               "additionalProperties": false}
  },
  "required": ["weight"],
  "additionalProperties": false
})");

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const YAML::Node node = grasp::config::parse_yaml(text, "fuzz.yaml");
        const nlohmann::json config = grasp::config::checked_plugin_config(node, "fuzz.yaml", "0_step", schema);
        config.dump();  // what the plugin is handed must be writable as JSON text
    } catch (const grasp::InputError&) {
    }
    return 0;
}
