#include <grasp/config/plugin_config.hpp>

#include <grasp/config/json_schema.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/util/diagnostic.hpp>
#include <grasp/util/utf8.hpp>
#include <grasp/util/yaml_number.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace grasp::config {

namespace {

nlohmann::json scalar_to_json(const YAML::Node& node) {
    const std::string& text = node.Scalar();
    if (node.Tag() != "?") return text;  // quoted or explicitly tagged: a string
    if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") return nullptr;
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
    long long integer = 0;
    if (parse_integer(node, integer)) return integer;
    double number = 0.0;
    if (parse_double(node, number)) return number;
    return text;
}

// A YAML alias is a reference, but JSON is a tree: nine levels of ten aliases each expand 2 KB of YAML into a billion
// values. No plugin configuration comes near this many.
constexpr std::size_t max_values = 1'000'000;

[[noreturn]] void refuse_text(const YAML::Node& node, const std::filesystem::path& file, const std::string& pointer) {
    throw InputError({{Severity::error, location_of(node, file), pointer.empty() ? "" : pointer.substr(1),
                       "not valid UTF-8 text (save the file as UTF-8)"}});
}

// The number of values `node` becomes in JSON, counted over the YAML graph (each aliased node once, memoised by
// its position) so that a bomb is measured in the time of its text, not of its expansion. Stops counting past
// max_values.
std::size_t expanded_size(const YAML::Node& node, std::map<std::size_t, std::size_t>& sizes) {
    if (!(node.IsMap() || node.IsSequence())) return 1;
    const bool shareable = !node.Mark().is_null();
    const auto position = static_cast<std::size_t>(node.Mark().pos);
    if (shareable) {
        if (const auto known = sizes.find(position); known != sizes.end()) return known->second;
        // Counted as too large while it is being counted: a node that contains itself (found by fuzz_plugin_config)
        // would expand forever.
        sizes[position] = max_values + 1;
    }
    std::size_t size = 1;
    for (const auto& item : node) {
        size += expanded_size(node.IsMap() ? item.second : YAML::Node(item), sizes);
        if (size > max_values) break;
    }
    if (shareable) sizes[position] = size;
    return size;
}

void convert(const YAML::Node& node, const std::filesystem::path& file, const std::string& pointer, LocatedJson& out,
             nlohmann::json& target) {
    out.locations[pointer] = location_of(node, file);
    switch (node.Type()) {
    case YAML::NodeType::Map:
        target = nlohmann::json::object();
        for (const auto& entry : node) {
            const std::string key = entry.first.Scalar();
            if (!is_utf8(key)) refuse_text(entry.first, file, pointer);
            convert(entry.second, file, pointer + "/" + key, out, target[key]);
        }
        break;
    case YAML::NodeType::Sequence:
        target = nlohmann::json::array();
        for (std::size_t i = 0; i < node.size(); ++i) {
            target.push_back(nullptr);
            convert(node[i], file, pointer + "/" + std::to_string(i), out, target.back());
        }
        break;
    case YAML::NodeType::Scalar:
        if (!is_utf8(node.Scalar())) refuse_text(node, file, pointer);
        target = scalar_to_json(node);
        // JSON has no infinity or NaN: the plugin would receive null and report "the wrong type (null)".
        if (target.is_number_float() && !std::isfinite(target.get<double>())) {
            throw InputError({{Severity::error, location_of(node, file), pointer.empty() ? "" : pointer.substr(1),
                               node.Scalar() + " is not a finite number; plugin configurations take finite numbers"}});
        }
        break;
    default:
        target = nullptr;
        break;
    }
}

SourceLocation nearest_location(const LocatedJson& located, std::string pointer) {
    for (;;) {
        if (auto it = located.locations.find(pointer); it != located.locations.end()) return it->second;
        if (pointer.empty()) return {};
        pointer.erase(pointer.rfind('/'));
    }
}

}  // namespace

LocatedJson yaml_to_json(const YAML::Node& node, const std::filesystem::path& file) {
    std::map<std::size_t, std::size_t> sizes;
    if (expanded_size(node, sizes) > max_values) {
        throw InputError({{Severity::error, location_of(node, file), "",
                           "the configuration expands to more than " + std::to_string(max_values) +
                               " values (YAML aliases repeat what they name in full)"}});
    }
    LocatedJson out;
    convert(node, file, "", out, out.json);
    return out;
}

nlohmann::json checked_plugin_config(const YAML::Node& node, const std::filesystem::path& file,
                                     const std::string& key_prefix, const nlohmann::json& schema) {
    LocatedJson located;
    try {
        located = yaml_to_json(node, file);
    } catch (const InputError& e) {
        std::vector<Diagnostic> diagnostics = e.diagnostics();
        for (Diagnostic& d : diagnostics) {
            d.key = key_prefix.empty() || d.key.empty() ? key_prefix + d.key : key_prefix + "/" + d.key;
        }
        throw InputError(std::move(diagnostics));
    }
    if (located.json.is_null()) located.json = nlohmann::json::object();  // "3_STEP:" with nothing under it
    std::vector<Diagnostic> diagnostics;
    for (const SchemaViolation& violation : validate(located.json, schema)) {
        SourceLocation where = nearest_location(located, violation.pointer);
        if (where.file.empty()) where = location_of(node, file);
        diagnostics.push_back({Severity::error, where, key_prefix + violation.pointer, violation.message});
    }
    // In the order a reader meets them in the file, not the JSON object's key order.
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::tie(a.location.line, a.location.column) < std::tie(b.location.line, b.location.column);
    });
    if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
    return located.json;
}

namespace {

template <class Json>
void emit(YAML::Emitter& out, const Json& value) {
    if (value.is_object()) {
        out << YAML::BeginMap;
        for (const auto& [key, member] : value.items()) {
            out << YAML::Key << key << YAML::Value;
            emit(out, member);
        }
        out << YAML::EndMap;
    } else if (value.is_array()) {
        // Lists of numbers and words in flow style, lists of maps (moveit_msgs' grasps) as blocks a reader can follow.
        if (std::none_of(value.begin(), value.end(), [](const Json& m) { return m.is_structured(); })) {
            out << YAML::Flow;
        }
        out << YAML::BeginSeq;
        for (const auto& member : value) emit(out, member);
        out << YAML::EndSeq;
    } else if (value.is_string()) {
        out << YAML::DoubleQuoted << value.template get<std::string>();
    } else if (value.is_number_float()) {
        out << yaml_number(value.template get<double>());  // JSON's 1e-17 would be text to a YAML 1.1 reader
    } else {
        out << value.dump();  // null, true, false and whole numbers in JSON's spelling are YAML's too
    }
}

template <class Json>
std::string yaml_document(const Json& value) {
    YAML::Emitter out;
    emit(out, value);
    return std::string(out.c_str()) + "\n";
}

}  // namespace

std::string json_to_yaml(const nlohmann::json& value) { return yaml_document(value); }
std::string json_to_yaml(const nlohmann::ordered_json& value) { return yaml_document(value); }

}  // namespace grasp::config
