#include <grasp/config/json_schema.hpp>
#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/daemon/localisation_editor.hpp>
#include <grasp/daemon/request_codec.hpp>
#include <grasp/plugins/instance.hpp>
#include <grasp/plugins/library.hpp>
#include <grasp/util/atomic_file.hpp>

#include <yaml-cpp/yaml.h>

#include <tuple>

namespace grasp::daemon {

using namespace grasp::web;  // the HTTP layer graspd answers through

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A command line beyond this is no localiser's start-up; far beyond it, exec fails with E2BIG at run time.
constexpr std::size_t max_command_length = 4096;

}  // namespace

LocalisationEditor::LocalisationEditor(const DaemonConfig& config, const plugins::Catalog& catalog) :
    config_(config), catalog_(catalog) {
    for (const LocaliserConfig* l : {&config.tool_localiser, &config.object_localiser}) {
        Role& r = l == &config.tool_localiser ? tool_ : object_;
        r = {l->plugin.name, l->executor_cmd, l->terminator_cmd, l->plugin_config, l->plugin_config_file, {}};
        if (!l->plugin_config_file.empty()) r.files[l->plugin.name] = l->plugin_config_file;
    }
}

fs::path LocalisationEditor::file_of(const std::string& role, const Role& r, const std::string& plugin) const {
    const auto known = r.files.find(plugin);
    if (known != r.files.end()) return known->second;
    return config_.file.parent_path() / (role + "_" + plugin + ".yaml");
}

std::optional<std::string> LocalisationEditor::trial_load_refusal(const plugins::PluginDescription& plugin,
                                                                  const json& config,
                                                                  const fs::path& config_file) const {
    plugins::HostOptions options;
    options.config_dir = config_file.parent_path();
    try {
        plugins::PluginInstance(plugins::PluginLibrary::open(plugin.path), plugin.id, config, options);
    } catch (const std::exception& e) {
        return std::string("graspd could not start ") + plugin.name + " with this configuration: " + e.what();
    }
    return std::nullopt;
}

// graspd.yaml with the role's entry changed, paths beside it written relative to it as a user writes them.
std::string LocalisationEditor::graspd_yaml_with(const std::string& role, const Role& wanted) const {
    YAML::Node root = YAML::Load(config::read_text_file(config_.file));
    YAML::Node entry = root["localisation"][role];
    entry["plugin_name"] = wanted.plugin_name;
    const fs::path relative = wanted.config_file.lexically_relative(config_.file.parent_path());
    const bool inside = !relative.empty() && *relative.begin() != "..";
    entry["plugin_config_file"] = (inside ? relative : wanted.config_file).string();
    for (const auto& [key, value] : {std::pair<const char*, const std::string&>{"executor_cmd", wanted.executor_cmd},
                                     {"terminator_cmd", wanted.terminator_cmd}}) {
        if (value.empty()) {
            entry.remove(key);
        } else {
            entry[key] = value;
        }
    }
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
}

LocalisationEditor::Role& LocalisationEditor::role(const std::string& name) { return name == "tool" ? tool_ : object_; }

json LocalisationEditor::describe() const {
    json plugins = json::array();
    for (const plugins::PluginDescription& p : catalog_.plugins()) {
        if (p.kind != "localisation") continue;
        plugins.push_back({{"name", p.name},
                           {"description", p.description},
                           {"version", p.version},
                           {"schema", json::parse(p.config_schema, nullptr, false)}});
    }
    json roles = json::object();
    for (const auto& [name, r] : {std::pair<const char*, const Role&>{"tool", tool_}, {"object", object_}}) {
        json configs = json::object();
        for (const plugins::PluginDescription& p : catalog_.plugins()) {
            if (p.kind != "localisation") continue;
            const fs::path file = file_of(name, r, p.name);
            std::error_code absent;
            if (!fs::is_regular_file(file, absent)) continue;
            try {
                configs[p.name] = config::yaml_to_json(config::load_yaml_file(file), file).json;
            } catch (const std::exception&) {
                // A file that does not read is not offered; saving over it writes a good one.
            }
        }
        configs[r.plugin_name] = r.config;
        roles[name] = {{"plugin_name", r.plugin_name},          {"config", r.config},
                       {"config_file", r.config_file.string()}, {"configs", std::move(configs)},
                       {"executor_cmd", r.executor_cmd},        {"terminator_cmd", r.terminator_cmd}};
    }
    return {{"roles", std::move(roles)}, {"plugins", std::move(plugins)}, {"config_file", config_.file.string()}};
}

ApiResponse LocalisationEditor::save(const std::string& name, const json& body) {
    if (name != "tool" && name != "object") return api_error(404, "the roles are tool and object", "role");
    try {
        require_known_members(body, {"plugin_name", "config", "executor_cmd", "terminator_cmd"});
    } catch (const InputError& e) {
        return api_error(400, e.diagnostics().front().message, e.diagnostics().front().key);
    }
    for (const auto& [key, value] : body.items()) {
        if (key != "config" && !value.is_string()) return api_error(400, "expected a string", key);
    }
    const std::string plugin_name = body.value("plugin_name", "");
    const plugins::PluginDescription* plugin = catalog_.find(plugin_name, "localisation");
    if (plugin == nullptr) return api_error(400, "no localisation plugin named '" + plugin_name + "'", "plugin_name");
    static const json no_config = json::object();
    const auto given = body.find("config");
    const json& config = given != body.end() ? *given : no_config;
    if (!config.is_object()) return api_error(400, "expected the plugin's configuration as an object", "config");
    const auto violations = config::validate(config, json::parse(plugin->config_schema));
    if (!violations.empty()) {
        ApiResponse refusal = api_error(400, violations.front().message, "config" + violations.front().pointer);
        refusal.body["violations"] = json::array();
        for (const auto& v : violations) {
            refusal.body["violations"].push_back({{"field", "config" + v.pointer}, {"message", v.message}});
        }
        return refusal;
    }
    Role& r = role(name);
    Role wanted{plugin_name,
                body.value("executor_cmd", r.executor_cmd),
                body.value("terminator_cmd", r.terminator_cmd),
                config,
                file_of(name, r, plugin_name),
                r.files};
    wanted.files[plugin_name] = wanted.config_file;
    // graspd runs these through /bin/sh at its next start or stop: only a caller holding api/token may change them,
    // on loopback too, where any local process reaches the API without one.
    for (const auto& [key, now, then] : {std::tuple{"executor_cmd", &wanted.executor_cmd, &r.executor_cmd},
                                         std::tuple{"terminator_cmd", &wanted.terminator_cmd, &r.terminator_cmd}}) {
        if (*now != *then && config_.token.empty()) {
            return api_error(403,
                             "graspd runs this command in a shell: it changes through the API only when graspd has "
                             "api/token; edit graspd.yaml instead",
                             key);
        }
        if (now->size() > max_command_length) {
            return api_error(400, "longer than " + std::to_string(max_command_length) + " characters", key);
        }
    }
    if (const auto refusal = trial_load_refusal(*plugin, config, wanted.config_file)) {
        return api_error(400, *refusal, "config");
    }
    // Everything that can fail before anything is written: graspd.yaml is read and re-emitted first, and the
    // plugin's file is put back when graspd.yaml then cannot be written.
    const bool entry_changes = wanted.plugin_name != r.plugin_name || wanted.executor_cmd != r.executor_cmd ||
                               wanted.terminator_cmd != r.terminator_cmd || wanted.config_file != r.config_file;
    std::optional<std::string> graspd_yaml;
    std::optional<std::string> plugin_file_before;
    try {
        if (entry_changes) graspd_yaml = graspd_yaml_with(name, wanted);
        std::error_code absent;
        if (fs::exists(wanted.config_file, absent)) plugin_file_before = config::read_text_file(wanted.config_file);
    } catch (const std::exception& e) {
        return api_error(500, std::string("could not save, nothing was written: ") + e.what());
    }
    json written = json::array();
    try {
        write_file_atomically(wanted.config_file, config::json_to_yaml(config));
    } catch (const std::exception& e) {
        return api_error(500, std::string("could not save, nothing was written: ") + e.what());
    }
    written.push_back(wanted.config_file.string());
    if (graspd_yaml) {
        try {
            // graspd.yaml changes only when what it says changes (its comments do not survive a rewrite).
            write_file_atomically(config_.file, *graspd_yaml);
            written.push_back(config_.file.string());
        } catch (const std::exception& e) {
            std::error_code ignored;
            try {
                if (plugin_file_before) {
                    write_file_atomically(wanted.config_file, *plugin_file_before);
                } else {
                    fs::remove(wanted.config_file, ignored);
                }
            } catch (const std::exception&) {
                // Both writes failed: the answer below says the save failed, and graspd.yaml is as it was.
            }
            return api_error(500, std::string("could not save, nothing was written: ") + e.what());
        }
    }
    r = std::move(wanted);
    return {200, {{"saved", std::move(written)}, {"applies", "when graspd next starts"}}};
}

}  // namespace grasp::daemon
