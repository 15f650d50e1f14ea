// One of graspd's two localisation methods (docs/domain.md §4): the executor it needs (an outer system started as a
// shell command, e.g. the tracker's driver), its localisation plugin, and the terminator run at the end.
#pragma once

#include <grasp/daemon/config.hpp>
#include <grasp/plugin_api.h>

#include <memory>
#include <optional>
#include <string>

namespace grasp {
class ChildProcess;
}
namespace grasp::plugins {
class PluginInstance;
}

namespace grasp::daemon {

class Localiser {
public:
    explicit Localiser(LocaliserConfig config);
    ~Localiser();
    Localiser(const Localiser&) = delete;
    Localiser& operator=(const Localiser&) = delete;

    // Starts the executor, then loads and creates the plugin. Throws when the plugin cannot be had.
    void start();

    // Empty when ready, else why not (the executor's end is a reason too).
    std::optional<std::string> not_ready();

    struct Outcome {
        grasp_status status = GRASP_OK;
        std::string message;
        grasp_pose_result result{};
    };
    // One pose over the configured acquisition window; blocks for up to the window plus the timeout.
    Outcome acquire();

    // The plugin, the terminator, then the executor's whole process group.
    void stop();

    const LocaliserConfig& config() const { return config_; }

private:
    LocaliserConfig config_;
    std::unique_ptr<ChildProcess> executor_;
    std::unique_ptr<plugins::PluginInstance> instance_;
    const grasp_localisation_interface* api_ = nullptr;
};

}  // namespace grasp::daemon
