#include <grasp/plugins/steps.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>

#include <algorithm>
#include <charconv>
#include <map>

namespace grasp::plugins {

namespace {

std::string available(const Catalog& catalog, const std::string& kind) {
    std::string names;
    for (const auto& plugin : catalog.plugins()) {
        if (plugin.kind == kind) names += (names.empty() ? "" : ", ") + plugin.name;
    }
    return names.empty() ? "none found" : names;
}

}  // namespace

std::vector<Step> read_steps(const YAML::Node& map, const std::filesystem::path& file, const StepsSpec& spec,
                             const Catalog& catalog, std::vector<Diagnostic>& diagnostics) {
    std::vector<Step> steps;
    auto error = [&](const YAML::Node& node, const std::string& key, const std::string& message) {
        diagnostics.push_back({Severity::error, config::location_of(node, file), key, message});
    };
    std::map<long long, std::string> orders;
    for (const auto& entry : map) {
        const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "";
        Step step;
        step.key = spec.key_prefix + name;
        step.location = config::location_of(entry.first, file);
        const std::size_t underscore = name.find('_');
        const char* begin = name.data();
        const auto [last, failure] =
            std::from_chars(begin, begin + (underscore == std::string::npos ? 0 : underscore), step.order);
        if (underscore == std::string::npos || underscore == 0 || failure != std::errc() ||
            last != begin + underscore || step.order < 0 || underscore + 1 == name.size()) {
            error(entry.first, step.key, "a step is named <order>_<" + spec.method_label + ">, e.g. " + spec.example);
            continue;
        }
        step.method = name.substr(underscore + 1);
        if (auto [it, fresh] = orders.emplace(step.order, name); !fresh) {
            error(entry.first, step.key, "order " + std::to_string(step.order) + " is already used by " + it->second);
            continue;
        }
        const PluginDescription* plugin = catalog.find(step.method, spec.kind);
        if (plugin == nullptr) {
            error(entry.first, step.key,
                  "no " + spec.kind_label + " plugin named '" + step.method +
                      "' (available: " + available(catalog, spec.kind) + ")");
            continue;
        }
        step.plugin = *plugin;
        try {
            step.config = config::checked_plugin_config(entry.second, file, step.key,
                                                        nlohmann::json::parse(plugin->config_schema));
        } catch (const InputError& e) {
            diagnostics.insert(diagnostics.end(), e.diagnostics().begin(), e.diagnostics().end());
            continue;
        }
        steps.push_back(std::move(step));
    }
    std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.order < b.order; });
    return steps;
}

std::unique_ptr<PluginInstance> instantiate(const Step& step, HostOptions options) {
    try {
        return std::make_unique<PluginInstance>(PluginLibrary::open(step.plugin.path), step.plugin.id, step.config,
                                                std::move(options));
    } catch (const ConfigRefused& e) {
        const std::string what = e.what();
        const std::size_t status = what.find(grasp_status_name(GRASP_ERROR_INVALID_CONFIG));
        throw InputError(
            {{Severity::error, step.location, step.key,
              "the plugin refused its configuration: " + (status == std::string::npos ? what : what.substr(status))}});
    } catch (const PluginError& e) {
        throw PluginError(step.key + ": " + e.what());
    }
}

}  // namespace grasp::plugins
