#include <grasp/plugins/instance.hpp>

#include <grasp/util/installation.hpp>

#include <grasp/dataset/io.hpp>
#include <grasp/plugins/candidate_views.hpp>

#include <grasp/sdk/plugin.hpp>

#include <spdlog/spdlog.h>

#include <array>
#include <cstring>

namespace grasp::plugins {

namespace {

spdlog::level::level_enum to_spdlog(int32_t level) {
    switch (level) {
    case GRASP_LOG_TRACE:
        return spdlog::level::trace;
    case GRASP_LOG_DEBUG:
        return spdlog::level::debug;
    case GRASP_LOG_INFO:
        return spdlog::level::info;
    case GRASP_LOG_WARN:
        return spdlog::level::warn;
    default:
        return spdlog::level::err;
    }
}

}  // namespace

HostServices::HostServices(std::string plugin_name, HostOptions options) :
    plugin_name_(std::move(plugin_name)), options_(std::move(options)), host_{} {
    if (!options_.cancelled) options_.cancelled = std::make_shared<std::atomic<bool>>(false);
    // Absolute, so a path the plugin got from resolve_path and hands back (to read_dataset, say) is not resolved twice.
    options_.config_dir = std::filesystem::absolute(options_.config_dir).lexically_normal();
    host_.struct_size = sizeof(grasp_host);
    host_.abi_version = GRASP_ABI_VERSION_INIT;
    host_.host_data = this;
    host_.name = "grasp";
    host_.version = GRASP_PLANNER_VERSION;
    host_.log = [](const grasp_host* host, int32_t level, const char* message) {
        spdlog::log(to_spdlog(level), "[{}] {}", self(host).plugin_name_, message ? message : "");
    };
    host_.report_progress = [](const grasp_host* host, double fraction, const char* stage) {
        if (const auto& callback = self(host).options_.on_progress) callback(fraction, stage ? stage : "");
    };
    host_.is_cancelled = [](const grasp_host* host) -> int32_t {
        return self(host).options_.cancelled->load() ? 1 : 0;
    };
    host_.resolve_path = [](const grasp_host* host, const char* path, char* out, uint32_t capacity,
                            uint32_t* required) -> grasp_status {
        if (path == nullptr) return GRASP_ERROR_INVALID_ARGUMENT;
        const std::filesystem::path given(path);
        std::filesystem::path found =
            given.is_absolute() ? given : (self(host).options_.config_dir / given).lexically_normal();
        // A relative path that is not beside the config may name a file grasp ships (robots/ur5_robot.urdf).
        if (std::error_code error; !given.is_absolute() && !std::filesystem::exists(found, error) &&
                                   std::filesystem::exists(installation::configs_dir() / given, error)) {
            found = (installation::configs_dir() / given).lexically_normal();
        }
        const std::string resolved = found.string();
        if (required) *required = static_cast<uint32_t>(resolved.size() + 1);
        if (out == nullptr || resolved.size() + 1 > capacity) return GRASP_ERROR_INVALID_ARGUMENT;
        std::memcpy(out, resolved.c_str(), resolved.size() + 1);
        return GRASP_OK;
    };
    host_.read_dataset = [](const grasp_host* host, const char* path, const grasp_candidate_sink* sink,
                            grasp_message* error) -> grasp_status {
        if (path == nullptr || sink == nullptr) return GRASP_ERROR_INVALID_ARGUMENT;
        try {
            const std::filesystem::path given(path);
            const auto file = given.is_absolute() ? given : self(host).options_.config_dir / given;
            const dataset::Dataset data = dataset::load_dataset(file);
            const CandidateViews views(data.candidates);
            for (const grasp_candidate& view : views.views()) {
                if (grasp_status status = sink->emit(sink->host_data, &view, -1, nullptr); status != GRASP_OK) {
                    return status;
                }
            }
            return GRASP_OK;
        } catch (const InputError& e) {
            sdk::write_message(error, e.what());
            return GRASP_ERROR_IO;
        } catch (const std::exception& e) {
            sdk::write_message(error, e.what());
            return GRASP_ERROR_INTERNAL;
        }
    };
}

HostServices& HostServices::self(const grasp_host* host) { return *static_cast<HostServices*>(host->host_data); }

PluginInstance::PluginInstance(std::shared_ptr<PluginLibrary> library, const std::string& plugin_id,
                               const nlohmann::json& config, HostOptions options) :
    library_(std::move(library)), descriptor_(library_->find(plugin_id)) {
    const std::string where = library_->path().string() + ": plugin '" + plugin_id + "'";
    if (descriptor_ == nullptr) throw PluginError(where + ": no such plugin in the library");
    host_ = std::make_unique<HostServices>(descriptor_->name ? descriptor_->name : plugin_id, std::move(options));
    std::array<char, 2048> message{};
    grasp_message error{message.data(), static_cast<uint32_t>(message.size()), 0};
    const std::string config_text = config.is_null() ? "{}" : config.dump();  // "no configuration" is an empty one
    const grasp_plugin_factory& factory = library_->factory();
    const grasp_status status =
        factory.create(&factory, plugin_id.c_str(), host_->raw(), config_text.c_str(), &plugin_, &error);
    if (status != GRASP_OK || plugin_ == nullptr) {
        if (plugin_ != nullptr && plugin_->destroy != nullptr) plugin_->destroy(plugin_);
        const std::string why =
            where + ": " + grasp_status_name(status) + (message[0] ? ": " + std::string(message.data()) : "");
        if (status == GRASP_ERROR_INVALID_CONFIG) throw ConfigRefused(why);
        throw PluginError(why);
    }
    if (plugin_->destroy == nullptr || plugin_->get_interface == nullptr) {
        throw PluginError(where + ": the instance has a NULL function");
    }
}

PluginInstance::~PluginInstance() { plugin_->destroy(plugin_); }

const void* PluginInstance::require_interface(const char* interface_id) const {
    const void* found = plugin_->get_interface(plugin_, interface_id);
    if (found == nullptr) {
        throw PluginError(library_->path().string() + ": plugin '" + descriptor_->id + "' has no interface " +
                          interface_id);
    }
    return found;
}

}  // namespace grasp::plugins
