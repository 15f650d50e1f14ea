// The GUI's localisation window (thesis Figure 4.10) behind GET /localisation and PUT /localisation/<role>: which
// plugin localises the tool and the object, its configuration checked against the plugin's JSON Schema (each error
// names its field), and the executor and terminator commands, saved atomically into graspd's files. A save takes
// effect when graspd next starts: the running localisers are never swapped under a teaching session.
#pragma once

#include <grasp/daemon/config.hpp>
#include <grasp/web/http_api.hpp>

#include <nlohmann/json.hpp>

namespace grasp::daemon {

class LocalisationEditor {
public:
    LocalisationEditor(const DaemonConfig& config, const plugins::Catalog& catalog);

    // Both roles as configured (and as last saved) and every localisation plugin of the catalog with its schema.
    nlohmann::json describe() const;
    // body: {plugin_name, config, executor_cmd?, terminator_cmd?}. 400 naming the field (`config/<pointer>` for a
    // schema violation, every violation under `violations`), or 200 with the files written.
    web::ApiResponse save(const std::string& role, const nlohmann::json& body);

private:
    struct Role {
        std::string plugin_name, executor_cmd, terminator_cmd;
        nlohmann::json config;
        std::filesystem::path config_file;
    };
    Role& role(const std::string& name);

    const DaemonConfig& config_;
    const plugins::Catalog& catalog_;
    Role tool_, object_;
};

}  // namespace grasp::daemon
