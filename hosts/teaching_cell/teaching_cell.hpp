// A teaching cell on this machine, with nothing real but the software: the handler tool (its firmware in simavr, or
// its software twin) on a pty behind a symlink that can be unplugged, a port for tracker-sim (which graspd starts as
// the tool localiser's executor), graspd itself as a child process, and an operator who presses buttons and watches
// the LED. `grasp demo` (hosts/grasp-demo) and the end-to-end tests (tests/integration/graspd_test.cpp) both drive
// graspd through it. Every wait has a timeout; what never happens is a CellError that says what was awaited.
#pragma once

#include <grasp/web/http_client.hpp>
#include <grasp/util/child_process.hpp>

#include "tool_stand_in.hpp"
#include "tool.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

namespace grasp::cell {

struct CellError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A loopback port, free now, that stays free until a program binds it by number: it lies below the kernel's
// ephemeral range, from which alone the kernel hands out ports (to bind(0) and to outgoing connections), and
// processes start their search at different places. For the tracker graspd starts from a fixed command line, whose
// port graspd must know before the tracker runs, so port 0 cannot serve; a port picked by binding 0 and released
// could be taken by any outgoing connection before the tracker binds it.
unsigned short unassigned_port();
// Whether something accepts connections on a loopback port.
bool port_open(unsigned short port);

// Polls `condition` every 20 ms until it holds (true) or `timeout` passes (one last look).
template <typename Condition>
bool eventually(Condition condition, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (condition()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return condition();
}

// Where the cell's programs are: an installation's, or a build tree's.
struct Programs {
    std::filesystem::path graspd, tracker_sim, tool_twin, tool_simulator, firmware_elf;
};

class TeachingCell {
public:
    // `folder` holds the tool's symlink (tool-tty) and whatever the caller writes there.
    TeachingCell(std::filesystem::path folder, Programs programs);
    ~TeachingCell();

    const std::filesystem::path& folder() const { return folder_; }

    // The tool -------------------------------------------------------------------------------------------------------
    // Plugs in a fresh tool: the firmware in simavr when asked and both it and the simulator exist, else the twin.
    // Returns what it plugged in, for the operator's log.
    std::string plug_tool(bool firmware_in_simavr = false);
    void unplug_tool();
    // The cable pulled and plugged back: the link drops (graspd sees it hang up) and the tool keeps its state.
    void pull_cable();
    ToolStandIn& tool();
    std::filesystem::path tool_device() const { return folder_ / "tool-tty"; }

    // The tracker ----------------------------------------------------------------------------------------------------
    unsigned short tracker_port() const { return tracker_port_; }
    // The executor command that starts tracker-sim on the cell's port, with `options` ("--heartbeat 0.1 ...").
    std::string tracker_command(const std::string& options) const;
    // One line of tracker-sim's control protocol ({"type": "sim_set", ...}), applied when it returns (a sim_mute:
    // sent); tracker_sim::ControlError when tracker-sim refuses it or does not answer.
    void tell_tracker(const nlohmann::json& message) const;

    // graspd ---------------------------------------------------------------------------------------------------------
    // Starts graspd on `config` (its stderr to `log` when given) and waits for its API.
    void start_graspd(const std::filesystem::path& config, const std::filesystem::path& log = {});
    ChildProcess& graspd();
    unsigned short api_port() const { return api_port_; }
    web::HttpReply call(const std::string& method, const std::string& target, const std::string& body = "") const;
    nlohmann::json status() const { return call("GET", "/status").body; }
    // Waits until graspd is teaching and the tool reports Running.
    bool wait_teaching(std::chrono::milliseconds timeout);

    // The operator ---------------------------------------------------------------------------------------------------
    // A press of `ms`, let go, then a pause longer than the debounce.
    void press(handler_tool::pins::Pin button, uint32_t ms = 60);
    bool led_shows(uint8_t colour, std::chrono::milliseconds timeout = std::chrono::seconds(5));

private:
    std::filesystem::path folder_;
    Programs programs_;
    unsigned short tracker_port_ = 0, api_port_ = 0;
    std::unique_ptr<ToolStandIn> tool_;
    std::unique_ptr<ChildProcess> graspd_;
};

}  // namespace grasp::cell
