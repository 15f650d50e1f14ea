// The client side of tracker-sim's own control messages (sim_set, sim_drop, sim_mute; docs/protocol/stereo-tracker.md),
// for the tests and the demo that script an operator and a failing tracker.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <stdexcept>

namespace grasp::tracker_sim {

struct ControlError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Sends `message` on a connection of its own and returns once tracker-sim has applied it: tracker-sim handles a
// connection's lines in order, so a pose request sent after the message and answered proves it (and a sample taken
// after it); a sim_drop is proved by the connection closing. A sim_mute cannot be: a muted tracker answers nothing,
// so it returns once the message is sent and the caller waits for the silence's effect. Throws ControlError when
// tracker-sim refuses the message or does not answer within `timeout`.
void send_control(unsigned short port, const nlohmann::json& message,
                  std::chrono::milliseconds timeout = std::chrono::seconds(5));

}  // namespace grasp::tracker_sim
