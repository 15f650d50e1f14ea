#include "teaching_cell.hpp"

#include "sim_control.hpp"

#include <boost/asio.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>

namespace grasp::cell {

namespace asio = boost::asio;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

unsigned short unassigned_port() {
    int ephemeral_low = 32768;
    std::ifstream("/proc/sys/net/ipv4/ip_local_port_range") >> ephemeral_low;
    const int span = std::min(ephemeral_low - 1024, 16384);
    static std::atomic<int> picked{0};
    const int start = static_cast<int>((static_cast<long>(::getpid()) * 7919 + 101 * picked++) % span);
    asio::io_context io;
    for (int i = 0; i < span; ++i) {
        const auto port = static_cast<unsigned short>(ephemeral_low - span + (start + i) % span);
        boost::system::error_code error;
        asio::ip::tcp::acceptor acceptor(io);
        acceptor.open(asio::ip::tcp::v4(), error);
        if (!error) acceptor.bind({asio::ip::address_v4::loopback(), port}, error);
        if (!error) return port;
    }
    throw CellError("no free port below the ephemeral range");
}

bool port_open(unsigned short port) {
    asio::io_context io;
    asio::ip::tcp::socket socket(io);
    boost::system::error_code error;
    socket.connect({asio::ip::address_v4::loopback(), port}, error);
    return !error;
}

TeachingCell::TeachingCell(fs::path folder, Programs programs) :
    folder_(std::move(folder)), programs_(std::move(programs)), tracker_port_(unassigned_port()) {
    fs::create_directories(folder_);
}

TeachingCell::~TeachingCell() {
    graspd_.reset();  // graspd first: it must not see the tool vanish while it still teaches
    tool_.reset();
}

std::string TeachingCell::plug_tool(bool firmware_in_simavr) {
    std::string what;
    if (firmware_in_simavr && fs::exists(programs_.firmware_elf) && fs::exists(programs_.tool_simulator)) {
        tool_ = std::make_unique<ToolStandIn>(std::vector<std::string>{programs_.tool_simulator.string(), "--wait-go",
                                                                       "--realtime", programs_.firmware_elf.string()});
        tool_->go();
        what = "the real firmware (" + programs_.firmware_elf.string() + ") in simavr";
    } else {
        tool_ = std::make_unique<ToolStandIn>(std::vector<std::string>{programs_.tool_twin.string()});
        what = "its software twin (the firmware's logic built for this machine)";
    }
    fs::remove(tool_device());
    fs::create_symlink(tool_->pty(), tool_device());
    return what + ", on " + tool_->pty();
}

void TeachingCell::pull_cable() {
    const std::string replugged = tool().replug();
    fs::remove(tool_device());
    fs::create_symlink(replugged, tool_device());
}

void TeachingCell::unplug_tool() {
    tool_.reset();
    fs::remove(tool_device());
}

ToolStandIn& TeachingCell::tool() {
    if (!tool_) throw CellError("no tool is plugged in");
    return *tool_;
}

std::string TeachingCell::tracker_command(const std::string& options) const {
    return "exec '" + programs_.tracker_sim.string() + "' --port " + std::to_string(tracker_port_) + " " + options;
}

void TeachingCell::tell_tracker(const nlohmann::json& message) const {
    tracker_sim::send_control(tracker_port_, message);
}

void TeachingCell::start_graspd(const fs::path& config, const fs::path& log) {
    std::string command = "exec '" + programs_.graspd.string() + "' --config '" + config.string() + "'";
    if (!log.empty()) command += " 2>'" + log.string() + "'";
    graspd_ = std::make_unique<ChildProcess>(std::vector<std::string>{command},
                                             ChildProcess::Options{.capture_output = true, .through_shell = true});
    const auto port = graspd_->wait_for_line("LISTENING ", 30s);
    if (!port) {
        throw CellError("graspd did not start" + (log.empty() ? std::string() : "; see " + log.string()));
    }
    api_port_ = static_cast<unsigned short>(std::stoi(*port));
}

ChildProcess& TeachingCell::graspd() {
    if (!graspd_) throw CellError("graspd was not started");
    return *graspd_;
}

web::HttpReply TeachingCell::call(const std::string& method, const std::string& target, const std::string& body) const {
    return web::http_call(api_port_, method, target, body);
}

bool TeachingCell::wait_teaching(std::chrono::milliseconds timeout) {
    return eventually(
        [&] {
            const nlohmann::json s = status();
            return s.value("phase", "") == "teaching" && s["tool"].value("state", "") == "running";
        },
        timeout);
}

void TeachingCell::press(handler_tool::pins::Pin button, uint32_t ms) {
    const std::size_t ended = tool().pulses_ended();
    tool().press(button, ms);
    if (!eventually([&] { return tool().pulses_ended() > ended; }, std::chrono::milliseconds(ms) + 10s)) {
        throw CellError("the button never came up");
    }
    tool().pause(60);  // longer than the debounce, in the tool's time: simavr runs slow on a loaded machine
}

bool TeachingCell::led_shows(uint8_t colour, std::chrono::milliseconds timeout) {
    return tool().wait_for([&](const OutputLevels& l) { return l.led == colour; }, timeout);
}

}  // namespace grasp::cell
