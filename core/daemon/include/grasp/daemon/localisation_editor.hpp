// The GUI's localisation window (thesis Figure 4.10) behind GET /localisation and PUT /localisation/<role>: which
// plugin localises the tool and the object, its configuration checked against the plugin's JSON Schema (each error
// names its field), and the executor and terminator commands, saved atomically into graspd's files. A save takes
// effect when graspd next starts: the running localisers are never swapped under a teaching session, so a save is
// checked as that start would check it: the plugin is created once with the configuration (its files load) first.
// Each plugin keeps its own file per role (`<role>_<plugin>.yaml` beside graspd.yaml unless graspd.yaml names one),
// so switching a role to another plugin and back loses nothing; both files are written or neither.
#pragma once

#include <grasp/daemon/config.hpp>
#include <grasp/web/http_api.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

namespace grasp::daemon {

class LocalisationEditor {
public:
    LocalisationEditor(const DaemonConfig& config, const plugins::Catalog& catalog);

    // Both roles as configured (and as last saved), each with `configs`: the saved configuration of every plugin
    // that has a file for the role; and every localisation plugin of the catalog with its schema.
    nlohmann::json describe() const;
    // body: {plugin_name, config, executor_cmd?, terminator_cmd?}. 400 naming the field (`config/<pointer>` for a
    // schema violation, every violation under `violations`; `config` when the plugin refuses it), 500 when a file
    // cannot be written (then nothing was), or 200 with the files written.
    web::ApiResponse save(const std::string& role, const nlohmann::json& body);

private:
    struct Role {
        std::string plugin_name, executor_cmd, terminator_cmd;
        nlohmann::json config;
        std::filesystem::path config_file;
        std::map<std::string, std::filesystem::path> files;  // each plugin's configuration file for this role
    };
    Role& role(const std::string& name);
    std::filesystem::path file_of(const std::string& role, const Role& r, const std::string& plugin) const;
    std::optional<std::string> trial_load_refusal(const plugins::PluginDescription& plugin,
                                                  const nlohmann::json& config,
                                                  const std::filesystem::path& config_file) const;
    std::string graspd_yaml_with(const std::string& role, const Role& wanted) const;

    const DaemonConfig& config_;
    const plugins::Catalog& catalog_;
    Role tool_, object_;
};

}  // namespace grasp::daemon
