#include <grasp/config/json_schema.hpp>

#include <gtest/gtest.h>

using grasp::config::check_schema;
using grasp::config::defaults_of;
using grasp::config::validate;
using json = nlohmann::json;

namespace {

const json schema = json::parse(R"({
  "type": "object",
  "properties": {
    "weight": {"type": "number", "minimum": 1, "default": 1},
    "threshold": {"type": "number", "exclusiveMinimum": 0, "default": 0.5},
    "count": {"type": "integer", "maximum": 10},
    "mode": {"enum": ["fast", "exact"], "default": "fast"},
    "name": {"type": "string", "minLength": 2, "pattern": "^[a-z_]+$"},
    "sizes": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
    "nested": {"type": "object", "properties": {"on": {"type": "boolean", "default": true}}, "required": ["on"]}
  },
  "required": ["weight"],
  "additionalProperties": false
})");

std::vector<std::string> pointers(const json& instance) {
    std::vector<std::string> out;
    for (const auto& v : validate(instance, schema)) out.push_back(v.pointer);
    return out;
}

TEST(JsonSchema, AcceptsValidInstances) {
    EXPECT_TRUE(validate(json::parse(R"({"weight": 2, "count": 3, "mode": "exact", "name": "ab",
                                        "sizes": [1, 2, 3], "nested": {"on": false}})"),
                         schema)
                    .empty());
    EXPECT_TRUE(validate(json::parse(R"({"weight": 1.0, "count": 4.0})"), schema).empty()) << "4.0 is an integer";
}

TEST(JsonSchema, ReportsEveryViolationWithItsPointer) {
    EXPECT_EQ(pointers(json::parse(R"({"weight": 0.5})")), std::vector<std::string>{"/weight"});
    EXPECT_EQ(pointers(json::parse(R"({"weight": "1"})")), std::vector<std::string>{"/weight"});
    EXPECT_EQ(pointers(json::parse(R"({})")), std::vector<std::string>{"/weight"});
    EXPECT_EQ(pointers(json::parse(R"({"weight": 1, "threshold": 0})")), std::vector<std::string>{"/threshold"});
    EXPECT_EQ(pointers(json::parse(R"({"weight": 1, "count": 2.5})")), std::vector<std::string>{"/count"});
    EXPECT_EQ(pointers(json::parse(R"({"weight": 1, "count": 11})")), std::vector<std::string>{"/count"});
    EXPECT_EQ(pointers(json::parse(R"({"weight": 1, "mode": "slow"})")), std::vector<std::string>{"/mode"});
    EXPECT_EQ(pointers(json::parse(R"({"weight": 1, "name": "A"})")), (std::vector<std::string>{"/name", "/name"}));
    EXPECT_EQ(pointers(json::parse(R"({"weight": 1, "sizes": [1, "x"]})")),
              (std::vector<std::string>{"/sizes", "/sizes/1"}));
    EXPECT_EQ(pointers(json::parse(R"({"weight": 1, "nested": {}})")), std::vector<std::string>{"/nested/on"});
    const auto unknown = validate(json::parse(R"({"weight": 1, "wieght": 2})"), schema);
    ASSERT_EQ(unknown.size(), 1u);
    EXPECT_EQ(unknown[0].pointer, "/wieght");
    EXPECT_NE(unknown[0].message.find("unknown key"), std::string::npos);
    EXPECT_NE(unknown[0].message.find("weight"), std::string::npos);
}

TEST(JsonSchema, CombinatorsAndTypeLists) {
    const json any = json::parse(R"({"anyOf": [{"type": "string"}, {"type": "number", "minimum": 0}]})");
    EXPECT_TRUE(validate("x", any).empty());
    EXPECT_TRUE(validate(3, any).empty());
    EXPECT_FALSE(validate(-3, any).empty());
    const json one = json::parse(R"({"oneOf": [{"type": "number"}, {"type": "integer"}]})");
    EXPECT_TRUE(validate(1.5, one).empty());
    EXPECT_FALSE(validate(2, one).empty()) << "2 matches both";
    EXPECT_TRUE(validate(nullptr, json::parse(R"({"type": ["null", "string"]})")).empty());
}

TEST(JsonSchema, DefaultsMakeAnObject) {
    EXPECT_EQ(defaults_of(schema),
              json::parse(R"({"weight": 1, "threshold": 0.5, "mode": "fast", "nested": {"on": true}})"));
}

TEST(JsonSchema, ChecksTheSchemaItself) {
    EXPECT_TRUE(check_schema(schema).empty());
    EXPECT_FALSE(check_schema(json::parse(R"({"type": "object", "$ref": "#/x"})")).empty()) << "unsupported keyword";
    EXPECT_FALSE(check_schema(json::parse(R"({"type": "float"})")).empty());
    EXPECT_FALSE(check_schema(json::parse(R"({"properties": {"a": {"minimum": "zero"}}})")).empty());
    EXPECT_FALSE(check_schema(json::parse(R"({"type": "number", "minimum": 1, "default": 0})")).empty());
    EXPECT_FALSE(check_schema(json::parse(R"({"pattern": "("})")).empty());
    EXPECT_FALSE(check_schema(json::parse("[]")).empty());
}

}  // namespace
