// A loaded plugin library (Boost.DLL, RTLD_NOW | RTLD_LOCAL, loads serialised behind one mutex) with its ABI
// negotiated and its factory at hand. Instances hold a shared_ptr to it, so it stays loaded while they live.
#pragma once

#include <grasp/plugin_api.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::plugins {

// Every message names the library file.
class PluginError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The plugin refused its configuration (GRASP_ERROR_INVALID_CONFIG): a fault of the input, not of the plugin, for
// the values its schema cannot express ("min must not exceed max").
class ConfigRefused : public PluginError {
public:
    using PluginError::PluginError;
};

std::string format_version(const grasp_abi_version& version);

class PluginLibrary {
public:
    // Loads `path`; throws PluginError when it does not load, lacks the entry, speaks another ABI (different major
    // or newer minor than this host's) or offers no factory.
    static std::shared_ptr<PluginLibrary> open(const std::filesystem::path& path);
    ~PluginLibrary();
    PluginLibrary(const PluginLibrary&) = delete;
    PluginLibrary& operator=(const PluginLibrary&) = delete;

    const std::filesystem::path& path() const { return path_; }
    grasp_abi_version abi_version() const { return entry_->abi_version; }
    const grasp_plugin_entry_t& entry() const { return *entry_; }
    const grasp_plugin_factory& factory() const { return *factory_; }

    // Non-NULL descriptors of the factory, in its order.
    std::vector<const grasp_plugin_descriptor*> descriptors() const;
    const grasp_plugin_descriptor* find(const std::string& plugin_id) const;

private:
    struct Handle;
    PluginLibrary(std::filesystem::path path, std::unique_ptr<Handle> handle);

    std::filesystem::path path_;
    std::unique_ptr<Handle> handle_;
    const grasp_plugin_entry_t* entry_ = nullptr;
    const grasp_plugin_factory* factory_ = nullptr;
};

}  // namespace grasp::plugins
