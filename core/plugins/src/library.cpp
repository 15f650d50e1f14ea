#include <grasp/plugins/library.hpp>

#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>
#include <mutex>

namespace grasp::plugins {

namespace {
std::mutex& loading_mutex() {
    static std::mutex mutex;
    return mutex;
}
}  // namespace

struct PluginLibrary::Handle {
    boost::dll::shared_library library;
};

std::string format_version(const grasp_abi_version& version) {
    return std::to_string(version.major) + "." + std::to_string(version.minor) + "." + std::to_string(version.patch);
}

PluginLibrary::PluginLibrary(std::filesystem::path path, std::unique_ptr<Handle> handle) :
    path_(std::move(path)), handle_(std::move(handle)) {}

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::filesystem::path& path) {
    const std::lock_guard<std::mutex> lock(loading_mutex());
    const std::string name = path.string();
    auto handle = std::make_unique<Handle>();
    boost::system::error_code error;
    ::dlerror();
    handle->library.load(boost::dll::fs::path(name),
                         boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, error);
    if (error) {
        const char* reason = ::dlerror();
        throw PluginError(name + ": cannot load: " + (reason ? reason : error.message()));
    }
    if (!handle->library.has(GRASP_PLUGIN_ENTRY_SYMBOL)) {
        throw PluginError(name + ": not a plugin: it does not export " GRASP_PLUGIN_ENTRY_SYMBOL);
    }
    auto get_entry = handle->library.get<const grasp_plugin_entry_t*()>(GRASP_PLUGIN_ENTRY_SYMBOL);
    const grasp_plugin_entry_t* entry = get_entry();
    if (entry == nullptr) throw PluginError(name + ": " GRASP_PLUGIN_ENTRY_SYMBOL "() returned NULL");

    const grasp_abi_version host = GRASP_ABI_VERSION_INIT;
    if (!grasp_abi_is_compatible(host, entry->abi_version)) {
        throw PluginError(name + ": built for plugin ABI " + format_version(entry->abi_version) +
                          ", but this host speaks ABI " + format_version(host) +
                          " (the major must be equal and the plugin's minor not newer)");
    }
    if (entry->init == nullptr || entry->deinit == nullptr || entry->get_factory == nullptr) {
        throw PluginError(name + ": the entry has a NULL function");
    }
    if (entry->init() == 0) throw PluginError(name + ": init() failed");
    auto factory = static_cast<const grasp_plugin_factory*>(entry->get_factory(GRASP_PLUGIN_FACTORY_ID));
    if (factory == nullptr || factory->plugin_count == nullptr || factory->get_descriptor == nullptr ||
        factory->create == nullptr) {
        entry->deinit();
        throw PluginError(name + ": offers no usable " GRASP_PLUGIN_FACTORY_ID);
    }
    std::shared_ptr<PluginLibrary> library(new PluginLibrary(path, std::move(handle)));
    library->entry_ = entry;
    library->factory_ = factory;
    return library;
}

PluginLibrary::~PluginLibrary() {
    const std::lock_guard<std::mutex> lock(loading_mutex());
    entry_->deinit();
    handle_->library.unload();
}

std::vector<const grasp_plugin_descriptor*> PluginLibrary::descriptors() const {
    std::vector<const grasp_plugin_descriptor*> result;
    const uint32_t count = factory_->plugin_count(factory_);
    for (uint32_t i = 0; i < count; ++i) {
        if (const grasp_plugin_descriptor* d = factory_->get_descriptor(factory_, i)) result.push_back(d);
    }
    return result;
}

const grasp_plugin_descriptor* PluginLibrary::find(const std::string& plugin_id) const {
    for (const grasp_plugin_descriptor* d : descriptors()) {
        if (d->id != nullptr && plugin_id == d->id) return d;
    }
    return nullptr;
}

}  // namespace grasp::plugins
