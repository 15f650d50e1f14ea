#include <grasp/config/json_schema.hpp>

#include <cmath>
#include <map>
#include <regex>
#include <set>

namespace grasp::config {

namespace {

using json = nlohmann::json;

const std::set<std::string> annotation_keywords{"title",   "description", "default", "examples",
                                                "$schema", "$id",         "$comment"};
const std::set<std::string> assertion_keywords{"type",
                                               "properties",
                                               "required",
                                               "additionalProperties",
                                               "enum",
                                               "const",
                                               "minimum",
                                               "maximum",
                                               "exclusiveMinimum",
                                               "exclusiveMaximum",
                                               "minLength",
                                               "maxLength",
                                               "pattern",
                                               "items",
                                               "minItems",
                                               "maxItems",
                                               "allOf",
                                               "anyOf",
                                               "oneOf"};
const std::set<std::string> type_names{"null", "boolean", "object", "array", "number", "integer", "string"};

bool has_type(const json& value, const std::string& type) {
    if (type == "null") return value.is_null();
    if (type == "boolean") return value.is_boolean();
    if (type == "object") return value.is_object();
    if (type == "array") return value.is_array();
    if (type == "string") return value.is_string();
    if (type == "number") return value.is_number();
    if (type == "integer") {
        return value.is_number_integer() || (value.is_number_float() && std::isfinite(value.get<double>()) &&
                                             std::floor(value.get<double>()) == value.get<double>());
    }
    return false;
}

std::string type_of(const json& value) {
    if (value.is_number_integer()) return "integer";
    if (value.is_number()) return "number";
    return value.type_name();
}

std::string escape_pointer_token(const std::string& token) {
    std::string out;
    for (char c : token) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
}

void check_schema_at(const json& schema, const std::string& where, std::vector<std::string>& problems) {
    auto problem = [&](const std::string& text) {
        problems.push_back((where.empty() ? "(root)" : where) + ": " + text);
    };
    if (schema.is_boolean()) return;
    if (!schema.is_object()) {
        problem("a schema must be an object or a boolean");
        return;
    }
    for (const auto& [keyword, value] : schema.items()) {
        if (annotation_keywords.count(keyword)) continue;
        if (!assertion_keywords.count(keyword)) {
            problem("unsupported keyword '" + keyword + "'");
            continue;
        }
        if (keyword == "type") {
            const json types = value.is_array() ? value : json::array({value});
            for (const json& t : types) {
                if (!t.is_string() || !type_names.count(t.get<std::string>())) problem("invalid type " + t.dump());
            }
        } else if (keyword == "properties") {
            if (!value.is_object())
                problem("'properties' must be an object");
            else
                for (const auto& [name, sub] : value.items())
                    check_schema_at(sub, where + "/properties/" + name, problems);
        } else if (keyword == "required") {
            if (!value.is_array() ||
                !std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_string(); }))
                problem("'required' must be an array of strings");
        } else if (keyword == "additionalProperties" || keyword == "items") {
            check_schema_at(value, where + "/" + keyword, problems);
        } else if (keyword == "enum") {
            if (!value.is_array() || value.empty()) problem("'enum' must be a non-empty array");
        } else if (keyword == "minimum" || keyword == "maximum" || keyword == "exclusiveMinimum" ||
                   keyword == "exclusiveMaximum") {
            if (!value.is_number()) problem("'" + keyword + "' must be a number");
        } else if (keyword == "minLength" || keyword == "maxLength" || keyword == "minItems" || keyword == "maxItems") {
            if (!value.is_number_unsigned()) problem("'" + keyword + "' must be a non-negative integer");
        } else if (keyword == "pattern") {
            try {
                std::regex(value.get<std::string>(), std::regex::ECMAScript);
            } catch (const std::exception&) {
                problem("'pattern' must be a valid regular expression");
            }
        } else if (keyword == "allOf" || keyword == "anyOf" || keyword == "oneOf") {
            if (!value.is_array() || value.empty())
                problem("'" + keyword + "' must be a non-empty array");
            else
                for (std::size_t i = 0; i < value.size(); ++i)
                    check_schema_at(value[i], where + "/" + keyword + "/" + std::to_string(i), problems);
        }
    }
    if (schema.contains("default")) {
        for (const SchemaViolation& v : validate(schema["default"], schema)) {
            problem("the default does not satisfy the schema: " + v.message);
        }
    }
}

// A schema's pattern compiled once, not once per value it checks (a std::regex costs far more to build than to
// run). Patterns come from plugins' schemas, a handful per process; the cache is per thread and bounded.
const std::regex& compiled(const std::string& pattern) {
    constexpr std::size_t most_patterns = 256;
    thread_local std::map<std::string, std::regex> patterns;
    if (const auto found = patterns.find(pattern); found != patterns.end()) return found->second;
    if (patterns.size() >= most_patterns) patterns.clear();
    return patterns.emplace(pattern, std::regex(pattern, std::regex::ECMAScript)).first->second;
}

void validate_at(const json& value, const json& schema, const std::string& pointer, std::vector<SchemaViolation>& out) {
    if (schema.is_boolean()) {
        if (!schema.get<bool>()) out.push_back({pointer, "no value is allowed here"});
        return;
    }
    if (!schema.is_object()) return;
    auto fail = [&](const std::string& message) { out.push_back({pointer, message}); };

    if (auto it = schema.find("type"); it != schema.end()) {
        const json types = it->is_array() ? *it : json::array({*it});
        const bool matches = std::any_of(types.begin(), types.end(), [&](const json& t) {
            return t.is_string() && has_type(value, t.get<std::string>());
        });
        if (!matches) {
            fail("expected " + (types.size() == 1 ? types[0].get<std::string>() : types.dump()) + ", got " +
                 type_of(value));
            return;
        }
    }
    if (auto it = schema.find("enum"); it != schema.end() && it->is_array()) {
        if (std::find(it->begin(), it->end(), value) == it->end()) fail("must be one of " + it->dump());
    }
    if (auto it = schema.find("const"); it != schema.end() && value != *it) fail("must be " + it->dump());
    if (value.is_number()) {
        const double number = value.get<double>();
        auto bound = [&](const char* keyword, auto ok, const char* words) {
            if (auto it = schema.find(keyword); it != schema.end() && it->is_number() && !ok(number, it->get<double>()))
                fail(std::string("must be ") + words + " " + it->dump());
        };
        bound(
            "minimum", [](double v, double b) { return v >= b; }, "at least");
        bound(
            "maximum", [](double v, double b) { return v <= b; }, "at most");
        bound(
            "exclusiveMinimum", [](double v, double b) { return v > b; }, "greater than");
        bound(
            "exclusiveMaximum", [](double v, double b) { return v < b; }, "less than");
    }
    if (value.is_string()) {
        const auto length = value.get<std::string>().size();
        if (auto it = schema.find("minLength"); it != schema.end() && length < it->get<std::size_t>())
            fail("must have at least " + it->dump() + " characters");
        if (auto it = schema.find("maxLength"); it != schema.end() && length > it->get<std::size_t>())
            fail("must have at most " + it->dump() + " characters");
        if (auto it = schema.find("pattern");
            it != schema.end() && it->is_string() &&
            !std::regex_search(value.get<std::string>(), compiled(it->get<std::string>())))
            fail("must match the pattern " + it->dump());
    }
    if (value.is_array()) {
        if (auto it = schema.find("minItems"); it != schema.end() && value.size() < it->get<std::size_t>())
            fail("must have at least " + it->dump() + " items");
        if (auto it = schema.find("maxItems"); it != schema.end() && value.size() > it->get<std::size_t>())
            fail("must have at most " + it->dump() + " items");
        if (auto it = schema.find("items"); it != schema.end()) {
            for (std::size_t i = 0; i < value.size(); ++i)
                validate_at(value[i], *it, pointer + "/" + std::to_string(i), out);
        }
    }
    if (value.is_object()) {
        const json properties = schema.value("properties", json::object());
        if (auto it = schema.find("required"); it != schema.end() && it->is_array()) {
            for (const json& name : *it) {
                if (name.is_string() && !value.contains(name.get<std::string>()))
                    out.push_back(
                        {pointer + "/" + escape_pointer_token(name.get<std::string>()), "required key is missing"});
            }
        }
        for (const auto& [name, member] : value.items()) {
            const std::string member_pointer = pointer + "/" + escape_pointer_token(name);
            if (properties.contains(name)) {
                validate_at(member, properties[name], member_pointer, out);
            } else if (auto it = schema.find("additionalProperties"); it != schema.end()) {
                if (it->is_boolean() && !it->get<bool>()) {
                    std::string known;
                    for (const auto& [k, unused] : properties.items()) known += (known.empty() ? "" : ", ") + k;
                    out.push_back({member_pointer, "unknown key (known keys: " + known + ")"});
                } else {
                    validate_at(member, *it, member_pointer, out);
                }
            }
        }
    }
    if (auto it = schema.find("allOf"); it != schema.end() && it->is_array()) {
        for (const json& sub : *it) validate_at(value, sub, pointer, out);
    }
    auto count_matching = [&](const json& subs) {
        return std::count_if(subs.begin(), subs.end(), [&](const json& sub) {
            std::vector<SchemaViolation> ignored;
            validate_at(value, sub, pointer, ignored);
            return ignored.empty();
        });
    };
    if (auto it = schema.find("anyOf"); it != schema.end() && it->is_array() && count_matching(*it) == 0)
        fail("matches none of the allowed forms");
    if (auto it = schema.find("oneOf"); it != schema.end() && it->is_array() && count_matching(*it) != 1)
        fail("must match exactly one of the allowed forms");
}

}  // namespace

std::vector<std::string> check_schema(const json& schema) {
    std::vector<std::string> problems;
    check_schema_at(schema, "", problems);
    return problems;
}

std::vector<SchemaViolation> validate(const json& instance, const json& schema) {
    std::vector<SchemaViolation> violations;
    validate_at(instance, schema, "", violations);
    return violations;
}

json defaults_of(const json& schema) {
    if (!schema.is_object()) return json();
    if (schema.contains("default")) return schema["default"];
    json result = json::object();
    if (auto it = schema.find("properties"); it != schema.end() && it->is_object()) {
        for (const auto& [name, sub] : it->items()) {
            json value = defaults_of(sub);
            if (!value.is_null() && !(value.is_object() && value.empty() && !sub.contains("default")))
                result[name] = value;
        }
    }
    return result;
}

json sample_config_of(const json& schema) {
    json sample = defaults_of(schema);
    if (!sample.is_object()) return sample;
    const auto properties = schema.find("properties");
    if (properties == schema.end() || !properties->is_object()) return sample;
    for (const auto& [name, property] : properties->items()) {
        if (!property.is_object() || property.contains("default")) continue;
        const json examples = property.value("examples", json::array());
        if (!examples.is_array() || examples.empty()) continue;
        // An object's example goes over the defaults of its members.
        json value = sample.contains(name) ? sample[name] : json();
        if (value.is_object() && examples.front().is_object()) {
            value.merge_patch(examples.front());
        } else {
            value = examples.front();
        }
        sample[name] = value;
    }
    return sample;
}

}  // namespace grasp::config
