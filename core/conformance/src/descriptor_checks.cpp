// Descriptor checks: every plugin's metadata is complete, its ids unique, its configuration schema usable.

#include "check_support.hpp"

#include <grasp/config/json_schema.hpp>

#include <regex>
#include <set>

namespace grasp::conformance::detail {

namespace {

bool is_semver(const std::string& text) {
    static const std::regex semver(
        R"(^(0|[1-9]\d*)\.(0|[1-9]\d*)\.(0|[1-9]\d*)(-[0-9A-Za-z.-]+)?(\+[0-9A-Za-z.-]+)?$)");
    return std::regex_match(text, semver);
}

bool is_reverse_dns(const std::string& text) {
    static const std::regex id(R"(^[a-z][a-z0-9_-]*(\.[a-z0-9][a-z0-9_-]*)+$)");
    return std::regex_match(text, id);
}

}  // namespace

std::string descriptor_fields(const fs::path& path) {
    const Loaded loaded = load(path);
    const grasp_plugin_factory& factory = loaded.library->factory();
    const uint32_t count = factory.plugin_count(&factory);
    expect(factory.get_descriptor(&factory, count) == nullptr, "get_descriptor(count) is not NULL");
    expect(loaded.descriptors.size() == count, "get_descriptor returned NULL inside [0, count)");
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        auto text = [&](const char* value, const char* field, bool may_be_empty = false) {
            expect(value != nullptr, plugin_label(*d) + ": " + field + " is NULL");
            expect(may_be_empty || *value != '\0', plugin_label(*d) + ": " + field + " is empty");
            return std::string(value);
        };
        expect(d->struct_size >= sizeof(grasp_plugin_descriptor), "a descriptor's struct_size is too small");
        const std::string id = text(d->id, "id");
        expect(is_reverse_dns(id), "'" + id + "': the id must be reverse-DNS, lower case (org.example.kind.name)");
        text(d->name, "name");
        text(d->vendor, "vendor");
        expect(is_semver(text(d->version, "version")), plugin_label(*d) + ": version is not semver");
        text(d->description, "description");
        text(d->license, "license");
        text(d->url, "url", true);
        text(d->config_schema, "config_schema");
        expect(d->kind >= GRASP_KIND_LOCALISATION && d->kind <= GRASP_KIND_SCORING,
               plugin_label(*d) + ": kind " + std::to_string(d->kind) + " is not one of the four kinds");
        const uint64_t known_flags =
            GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC | GRASP_FLAG_EXPENSIVE | GRASP_FLAG_LOADER;
        expect((d->flags & ~known_flags) == 0, plugin_label(*d) + ": unknown flag bits set");
    }
    return std::to_string(count) + " plugin(s) with complete descriptors";
}

std::string descriptor_unique_ids(const fs::path& path) {
    const Loaded loaded = load(path);
    std::set<std::string> ids;
    std::map<std::string, std::string> names;  // "kind/name" must be unique too: configs refer to plugins by it
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        expect(ids.insert(d->id).second, std::string("the id '") + d->id + "' appears twice");
        const std::string name = std::string(grasp_kind_name(d->kind)) + "/" + d->name;
        expect(names.emplace(name, d->id).second, "the " + name + " plugin appears twice");
    }
    return "ids and names are unique";
}

std::string descriptor_config_schema(const fs::path& path) {
    const Loaded loaded = load(path);
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        const json schema = json::parse(d->config_schema, nullptr, false);
        expect(!schema.is_discarded(), plugin_label(*d) + ": config_schema is not valid JSON");
        expect(schema.is_object() && schema.value("type", "") == "object",
               plugin_label(*d) + ": config_schema must describe an object (\"type\": \"object\")");
        const std::vector<std::string> problems = config::check_schema(schema);
        expect(problems.empty(), plugin_label(*d) + ": config_schema: " + (problems.empty() ? "" : problems.front()));
        const auto violations = config::validate(config::sample_config_of(schema), schema);
        expect(violations.empty(),
               plugin_label(*d) + ": the schema's defaults (and examples) do not satisfy it: " +
                   (violations.empty() ? "" : violations.front().pointer + " " + violations.front().message));
    }
    return "every schema is a usable JSON Schema whose defaults satisfy it";
}

}  // namespace grasp::conformance::detail
