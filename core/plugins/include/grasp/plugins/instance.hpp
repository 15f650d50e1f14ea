// A live plugin instance and the host services it was given. It keeps its library loaded.
#pragma once

#include <grasp/plugins/library.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <string_view>

namespace grasp::plugins {

struct HostOptions {
    std::filesystem::path config_dir = ".";  // where relative paths resolve: the folder of the config file
    std::shared_ptr<std::atomic<bool>> cancelled = std::make_shared<std::atomic<bool>>(false);
    std::function<void(double fraction, std::string_view stage)> on_progress;
};

// Implements grasp_host over spdlog, the dataset reader and HostOptions. Thread-safe as the ABI requires.
class HostServices {
public:
    HostServices(std::string plugin_name, HostOptions options);
    HostServices(const HostServices&) = delete;
    HostServices& operator=(const HostServices&) = delete;

    const grasp_host* raw() const { return &host_; }
    const HostOptions& options() const { return options_; }
    void cancel() { options_.cancelled->store(true); }

private:
    static HostServices& self(const grasp_host* host);

    std::string plugin_name_;
    HostOptions options_;
    grasp_host host_;
};

class PluginInstance {
public:
    // Creates `plugin_id` from `library` with `config`; throws PluginError naming the file, the plugin and the
    // plugin's own message (an exception escaping the plugin never gets here: the boundary is C).
    PluginInstance(std::shared_ptr<PluginLibrary> library, const std::string& plugin_id, const nlohmann::json& config,
                   HostOptions options = {});
    ~PluginInstance();
    PluginInstance(const PluginInstance&) = delete;
    PluginInstance& operator=(const PluginInstance&) = delete;

    const grasp_plugin_descriptor& descriptor() const { return *descriptor_; }
    grasp_plugin* raw() const { return plugin_; }
    HostServices& host() { return *host_; }
    const PluginLibrary& library() const { return *library_; }

    // The instance's interface `interface_id`; throws PluginError when it has none.
    template <class Interface>
    const Interface& interface(const char* interface_id) const {
        return *static_cast<const Interface*>(require_interface(interface_id));
    }

private:
    const void* require_interface(const char* interface_id) const;

    std::shared_ptr<PluginLibrary> library_;
    const grasp_plugin_descriptor* descriptor_;
    std::unique_ptr<HostServices> host_;
    grasp_plugin* plugin_ = nullptr;
};

}  // namespace grasp::plugins
