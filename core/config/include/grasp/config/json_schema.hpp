// Plugin configuration schemas: a validator for the JSON Schema subset plugins may use (draft 2020-12 keywords
// type, properties, required, additionalProperties, enum, const, minimum, maximum, exclusiveMinimum,
// exclusiveMaximum, minLength, maxLength, pattern, items, minItems, maxItems, allOf, anyOf, oneOf, plus the
// annotations title, description, default, examples, $schema, $id, $comment). Debian packages no C++ validator.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace grasp::config {

struct SchemaViolation {
    std::string pointer;  // JSON pointer of the offending value: "/weight", "" for the root
    std::string message;
};

// Problems with the schema itself: unsupported keywords, keyword values of the wrong type, defaults that do not
// satisfy their own schema. Empty when the schema is usable.
std::vector<std::string> check_schema(const nlohmann::json& schema);

std::vector<SchemaViolation> validate(const nlohmann::json& instance, const nlohmann::json& schema);

// The object made of every property's default (recursively for object properties with defaults inside).
nlohmann::json defaults_of(const nlohmann::json& schema);

// A configuration that should be valid: the defaults, plus the first of its "examples" for each key that has no
// default (a required key, or one of several alternatives such as urdf_file). The conformance suite uses it.
nlohmann::json sample_config_of(const nlohmann::json& schema);

}  // namespace grasp::config
