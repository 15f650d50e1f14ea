#include <grasp/daemon/localiser.hpp>

#include <grasp/plugins/instance.hpp>
#include <grasp/util/child_process.hpp>
#include <grasp/util/process.hpp>

#include <spdlog/spdlog.h>

#include <array>

namespace grasp::daemon {

Localiser::Localiser(LocaliserConfig config) : config_(std::move(config)) {}

Localiser::~Localiser() = default;

void Localiser::start() {
    if (!config_.executor_cmd.empty()) {
        spdlog::info("{} localiser: starting '{}'", config_.role, config_.executor_cmd);
        executor_ = std::make_unique<ChildProcess>(
            std::vector<std::string>{config_.executor_cmd},
            ChildProcess::Options{.capture_output = false, .output_to_stderr = true, .through_shell = true});
    }
    plugins::HostOptions options;
    options.config_dir = config_.config_dir;
    instance_ = std::make_unique<plugins::PluginInstance>(plugins::PluginLibrary::open(config_.plugin.path),
                                                          config_.plugin.id, config_.plugin_config, options);
    api_ = &instance_->interface<grasp_localisation_interface>(GRASP_LOCALISATION_INTERFACE_ID);
}

std::optional<std::string> Localiser::not_ready() {
    if (executor_ && !executor_->running()) {
        return "its executor '" + config_.executor_cmd + "' ended (status " +
               std::to_string(executor_->exit_status().value_or(-1)) + ")";
    }
    std::array<char, 512> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    if (api_->check_ready(instance_->raw(), &message) == GRASP_OK) return std::nullopt;
    return std::string(text.data());
}

Localiser::Outcome Localiser::acquire() {
    Outcome o;
    std::array<char, 512> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_pose_request request{sizeof(grasp_pose_request), 0, config_.acquisition_window_s + config_.timeout_s,
                                     config_.acquisition_window_s};
    o.status = api_->get_pose(instance_->raw(), &request, &o.result, &message);
    o.message = text.data();
    return o;
}

void Localiser::stop() {
    instance_.reset();
    if (!config_.terminator_cmd.empty()) {
        spdlog::info("{} localiser: running '{}'", config_.role, config_.terminator_cmd);
        const ProcessResult r = run_process({"/bin/sh", "-c", config_.terminator_cmd}, {std::chrono::seconds(10), {}});
        if (!r.succeeded()) spdlog::warn("{} localiser: the terminator {}", config_.role, r.describe_end());
    }
    executor_.reset();
}

}  // namespace grasp::daemon
