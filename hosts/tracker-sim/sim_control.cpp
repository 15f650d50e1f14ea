#include "sim_control.hpp"

#include <boost/asio.hpp>

#include <functional>
#include <istream>
#include <string>

namespace grasp::tracker_sim {

namespace asio = boost::asio;

void send_control(unsigned short port, const nlohmann::json& message, std::chrono::milliseconds timeout) {
    asio::io_context io;
    asio::ip::tcp::socket socket(io);
    socket.connect({asio::ip::address_v4::loopback(), port});
    const std::string type = message.value("type", "");
    std::string lines = message.dump() + "\n";
    if (type != "sim_drop" && type != "sim_mute") {
        const nlohmann::json probe{
            {"type", "pose_request"}, {"id", 1}, {"marker", message.value("marker", "tool")}, {"window_s", 0.0}};
        lines += probe.dump() + "\n";
    }
    asio::write(socket, asio::buffer(lines));
    if (type == "sim_mute") return;
    asio::streambuf input;
    std::string refusal;
    bool applied = false;
    std::function<void()> read_line = [&] {
        asio::async_read_until(socket, input, '\n', [&](const boost::system::error_code& error, std::size_t) {
            if (error) {
                applied = type == "sim_drop";
                return;
            }
            std::istream stream(&input);
            std::string line;
            std::getline(stream, line);
            const nlohmann::json reply = nlohmann::json::parse(line, nullptr, false);
            const std::string reply_type = reply.is_object() ? reply.value("type", "") : "";
            if (reply_type == "error" && reply.value("id", 0) == 0) {
                refusal = reply.value("message", line);
                return;
            }
            if (reply_type == "pose_reply" || reply_type == "error") {  // "not_visible" answers the probe too
                applied = true;
                return;
            }
            read_line();  // the hello, a heartbeat
        });
    };
    read_line();
    io.run_for(timeout);
    if (!refusal.empty()) throw ControlError("tracker-sim refused " + message.dump() + ": " + refusal);
    if (!applied) {
        throw ControlError("tracker-sim did not acknowledge " + message.dump() + " within " +
                           std::to_string(timeout.count()) + " ms");
    }
}

}  // namespace grasp::tracker_sim
