#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>

#include <gtest/gtest.h>

using namespace grasp;

namespace {

const nlohmann::json schema = nlohmann::json::parse(R"({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1},
    "frame": {"type": "string"},
    "active": {"type": "boolean"},
    "leaf_sizes": {"type": "array", "items": {"type": "number"}}
  },
  "additionalProperties": false
})");

TEST(PluginConfig, YamlScalarsFollowTheCoreSchema) {
    const YAML::Node node =
        config::parse_yaml("a: 1\nb: 1.5\nc: true\nd: ~\ne: '12'\nf: text\ng: [1, x]\nh: -3e2\n", "f.yaml");
    const nlohmann::json json = config::yaml_to_json(node, "f.yaml").json;
    EXPECT_EQ(json, nlohmann::json::parse(R"({"a": 1, "b": 1.5, "c": true, "d": null, "e": "12", "f": "text",
                                              "g": [1, "x"], "h": -300.0})"));
}

TEST(PluginConfig, ViolationsNameFileLineAndTheFullKey) {
    const YAML::Node pipeline = config::parse_yaml(
        "pipeline:\n  1_STEP:\n    weight: 0.5\n    frame: 3\n    leaf_sizes: [0.01, big]\n    wieght: 2\n",
        "cascade.yaml");
    try {
        config::checked_plugin_config(pipeline["pipeline"]["1_STEP"], "cascade.yaml", "pipeline/1_STEP", schema);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        std::vector<std::string> lines;
        for (const Diagnostic& d : e.diagnostics()) lines.push_back(d.to_string());
        ASSERT_EQ(lines.size(), 4u);
        EXPECT_EQ(lines[0], "cascade.yaml:3:13: error: pipeline/1_STEP/weight: must be at least 1");
        EXPECT_EQ(lines[1], "cascade.yaml:4:12: error: pipeline/1_STEP/frame: expected string, got integer");
        EXPECT_EQ(lines[2], "cascade.yaml:5:24: error: pipeline/1_STEP/leaf_sizes/1: expected number, got string");
        EXPECT_EQ(lines[3].rfind("cascade.yaml:6:13: error: pipeline/1_STEP/wieght: unknown key", 0), 0u) << lines[3];
    }
}

TEST(PluginConfig, AnEmptyEntryIsAnEmptyObject) {
    const YAML::Node node = config::parse_yaml("1_STEP:\n", "p.yaml");
    EXPECT_EQ(config::checked_plugin_config(node["1_STEP"], "p.yaml", "1_STEP", schema), nlohmann::json::object());
}

}  // namespace
