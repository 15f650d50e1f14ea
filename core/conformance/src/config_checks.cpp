// Configuration checks: malformed and wrong-typed configurations are refused, schema-valid random ones handled.

#include "check_support.hpp"

#include <grasp/config/json_schema.hpp>

#include <random>

namespace grasp::conformance::detail {

namespace {

json wrong_value_for(const json& property_schema) {
    const std::string type = property_schema.value("type", "");
    if (type == "string") return 12345;
    if (type == "number" || type == "integer" || type == "boolean" || type == "array" || type == "object") {
        return "not a " + type;
    }
    return nullptr;
}

}  // namespace

std::string config_refuses_malformed(const fs::path& path) {
    const Loaded loaded = load(path);
    plugins::HostServices host("conformance", {});
    int refused = 0;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        auto must_refuse = [&](const std::string& config, const std::string& what) {
            RawCreate created = raw_create(loaded, d->id, config.c_str(), host.raw());
            if (created.plugin) created.plugin->destroy(created.plugin);
            expect(created.status != GRASP_OK && created.plugin == nullptr, plugin_label(*d) + ": accepted " + what);
            expect(!created.message.empty(), plugin_label(*d) + ": refused " + what + " without a message");
            ++refused;
        };
        must_refuse("{not json", "malformed JSON");
        must_refuse("[1, 2, 3]", "a configuration that is not an object");
        const json schema = json::parse(d->config_schema);
        const json defaults = config::sample_config_of(schema);
        const json properties = schema.value("properties", json::object());
        for (const auto& [name, property] : properties.items()) {
            const json wrong = wrong_value_for(property);
            if (wrong.is_null()) continue;
            json config = defaults.is_object() ? defaults : json::object();
            config[name] = wrong;
            must_refuse(config.dump(), "a wrong-typed '" + name + "' (" + wrong.dump() + ")");
        }
    }
    return std::to_string(refused) + " malformed configurations refused with a message";
}

namespace {

// A random value that satisfies `schema` (for the subset check_schema accepts).
json random_value(const json& schema, std::mt19937& random, int depth = 0) {
    if (schema.contains("const")) return schema["const"];
    if (schema.contains("enum")) {
        const json& options = schema["enum"];
        return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(random)];
    }
    std::string type = "null";
    if (schema.contains("type"))
        type = schema["type"].is_array() ? schema["type"][0].get<std::string>() : schema["type"].get<std::string>();
    if (type == "boolean") return std::bernoulli_distribution(0.5)(random);
    if (type == "number" || type == "integer") {
        double low = schema.value("minimum", schema.value("exclusiveMinimum", -1000.0));
        double high = schema.value("maximum", schema.value("exclusiveMaximum", 1000.0));
        if (high < low) std::swap(low, high);
        double value = std::uniform_real_distribution<double>(low, high)(random);
        if (type == "integer") {
            value = std::ceil(value);
            if (value > high) value = std::floor(high);
            return static_cast<long long>(value);
        }
        if (schema.contains("exclusiveMinimum") && value <= low) value = std::nextafter(low, high);
        return value;
    }
    if (type == "string") {
        const std::size_t length = std::max<std::size_t>(schema.value("minLength", 0u), 1 + random() % 12);
        std::string text;
        for (std::size_t i = 0; i < length; ++i) text += static_cast<char>('a' + random() % 26);
        return text;
    }
    if (type == "array") {
        json array = json::array();
        const std::size_t low = schema.value("minItems", 0u);
        const std::size_t high = schema.value("maxItems", low + 4);
        const std::size_t count = low + (high > low ? random() % (high - low + 1) : 0);
        for (std::size_t i = 0; i < count && depth < 4; ++i)
            array.push_back(random_value(schema.value("items", json::object()), random, depth + 1));
        return array;
    }
    if (type == "object") {
        json object = json::object();
        const json required = schema.value("required", json::array());
        const json properties = schema.value("properties", json::object());
        for (const auto& [name, sub] : properties.items()) {
            const bool needed = std::find(required.begin(), required.end(), name) != required.end();
            if ((needed || std::bernoulli_distribution(0.7)(random)) && depth < 4)
                object[name] = random_value(sub, random, depth + 1);
        }
        return object;
    }
    return nullptr;
}

}  // namespace

std::string config_fuzz(const fs::path& path) {
    const Loaded loaded = load(path);
    int created_count = 0;
    int refused = 0;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        const json schema = json::parse(d->config_schema);
        std::mt19937 random(1234);
        for (int round = 0; round < 60; ++round) {
            const json config = random_value(schema, random);
            if (!config::validate(config, schema).empty()) continue;  // the host never passes these
            plugins::HostServices host("conformance", {});
            RawCreate created = raw_create(loaded, d->id, config.dump().c_str(), host.raw());
            if (created.status == GRASP_OK) {
                expect(created.plugin != nullptr, plugin_label(*d) + ": create returned OK and no instance");
                created.plugin->destroy(created.plugin);
                ++created_count;
            } else {
                expect(created.plugin == nullptr, plugin_label(*d) + ": a failed create returned an instance");
                expect(created.status == GRASP_ERROR_INVALID_CONFIG || created.status == GRASP_ERROR_IO ||
                           created.status == GRASP_ERROR_NOT_READY,
                       plugin_label(*d) + ": a schema-valid configuration " + config.dump() + " failed with " +
                           grasp_status_name(created.status) + ": " + created.message);
                expect(!created.message.empty(),
                       plugin_label(*d) + ": refused " + config.dump() + " without a message");
                ++refused;
            }
        }
    }
    return std::to_string(created_count) + " random schema-valid configurations accepted, " + std::to_string(refused) +
           " refused with a message";
}

}  // namespace grasp::conformance::detail
