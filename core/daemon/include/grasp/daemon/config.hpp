// graspd's configuration (docs/domain.md §4, thesis §4.1.3): the tool link, the two localisation methods, where taught
// grasps go, the selection service and the listen address. Every error names the file, the line and the key.
#pragma once

#include <grasp/web/viewer_scene.hpp>
#include <grasp/plugins/catalog.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace grasp::daemon {

struct LocaliserConfig {
    std::string role;  // "tool" or "object"
    plugins::PluginDescription plugin;
    nlohmann::json plugin_config;
    std::filesystem::path plugin_config_file;  // empty: the plugin runs on its schema's defaults
    std::filesystem::path config_dir;          // relative paths in the plugin's config resolve here
    std::string executor_cmd, terminator_cmd;  // shell commands; empty: none
    double ready_timeout_s = 10.0;
    double acquisition_window_s = 0.0;
    double timeout_s = 5.0;  // for one get_pose, on top of the window
};

struct ToolConfig {
    std::string device;
    int baud = 115200;
    int gripper_type = 1;
    std::vector<double> gripper_parameters, dofs;
    int method_type = 2;  // mimic (configs/registry.yaml)
    int hold_ms = 0;      // 0: the firmware's default
};

struct DaemonConfig {
    std::filesystem::path file;
    ToolConfig tool;
    LocaliserConfig tool_localiser, object_localiser;
    std::filesystem::path output_dir;    // journal.jsonl lives here
    std::filesystem::path dataset_file;  // the export, rewritten atomically after every change
    std::filesystem::path object_model;  // optional: for selections that need the model
    std::map<std::string, std::filesystem::path> cascades;
    std::map<std::string, std::filesystem::path> datasets;  // pre-loaded at start
    std::vector<std::filesystem::path> data_dirs;           // where requests may name files; default: file's folder
    std::size_t max_pending_requests = 16;                  // selections and pre-loads queued or running
    std::string listen_address = "127.0.0.1";
    unsigned short port = 8080;
    std::string token;     // required by the API when not listening on a loopback address
    web::ViewerScene gui;  // what the web GUI draws; the object model defaults to teaching/object_model
};

// Reads `file`; plugins are found in `catalog` by the names the file gives. Throws InputError.
DaemonConfig load_daemon_config(const std::filesystem::path& file, const plugins::Catalog& catalog);

}  // namespace grasp::daemon
