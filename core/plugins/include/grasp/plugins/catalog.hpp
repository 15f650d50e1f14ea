// Finding plugin files and learning what they hold without trusting them: each file is probed in a child
// process with a timeout, so a library that crashes, aborts, hangs or has the wrong ABI becomes an error entry.
#pragma once

#include <grasp/plugins/library.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grasp::plugins {

// The built-in plugin folder, then `config_dirs` (made absolute: the user named them), then the colon-separated
// GRASP_PLUGIN_PATH as written.
std::vector<std::filesystem::path> plugin_search_dirs(const std::vector<std::filesystem::path>& config_dirs = {});

struct CatalogError {
    std::filesystem::path path;
    std::string error;
};

// What a search found, and what it would not load: a plugin is code run as the host's user, so a location anyone
// could have put it in is skipped (decision 0005).
struct PluginFiles {
    std::vector<std::filesystem::path> files;
    std::vector<CatalogError> skipped;  // relative, missing or world-writable locations, world-writable files
    std::vector<std::string> notes;     // locations reached through a symlink, and where it leads
};

// The `.so` files in `locations` (folders are listed, sorted by name; files are taken as they are), each once.
PluginFiles find_plugin_files(const std::vector<std::filesystem::path>& locations);

struct PluginDescription {
    std::string id, name, vendor, version, description, license, url, kind;
    uint64_t flags = 0;
    std::string config_schema;
    std::string abi;  // "1.0.0"
    std::filesystem::path path;
};

PluginDescription describe(const grasp_plugin_descriptor& descriptor, const PluginLibrary& library);
nlohmann::json to_json(const PluginDescription& description);
PluginDescription description_from_json(const nlohmann::json& json);

struct ProbeReport {
    std::filesystem::path path;
    std::optional<std::string> error;
    std::vector<PluginDescription> plugins;
};

nlohmann::json to_json(const ProbeReport& report);

// Loads `path` in this process (for the probe helper and --in-process runs).
ProbeReport probe_in_process(const std::filesystem::path& path);

// Runs the probe helper on `path` in a child process.
ProbeReport probe_in_child(const std::filesystem::path& path, std::chrono::duration<double> timeout,
                           const std::filesystem::path& helper);

class Catalog {
public:
    // Probes every file (a few at a time); duplicate plugin ids keep the first and report the others.
    static Catalog scan(const std::vector<std::filesystem::path>& files, std::chrono::duration<double> timeout,
                        const std::filesystem::path& helper);
    // The same for a search's files; what it skipped becomes errors() and its notes notes().
    static Catalog scan(const PluginFiles& found, std::chrono::duration<double> timeout,
                        const std::filesystem::path& helper);
    // What every host does first: the plugins of plugin_search_dirs(`config_dirs`), each probed by the installed
    // helper within `timeout`.
    static Catalog discover(const std::vector<std::filesystem::path>& config_dirs = {},
                            std::chrono::duration<double> timeout = std::chrono::seconds(5));

    const std::vector<PluginDescription>& plugins() const { return plugins_; }
    const std::vector<CatalogError>& errors() const { return errors_; }
    const std::vector<std::string>& notes() const { return notes_; }

    // By id, or by the name configs use ("euclidean"), optionally of one kind ("scoring").
    const PluginDescription* find(const std::string& id_or_name, const std::string& kind = "") const;

private:
    std::vector<PluginDescription> plugins_;
    std::vector<CatalogError> errors_;
    std::vector<std::string> notes_;
};

}  // namespace grasp::plugins
