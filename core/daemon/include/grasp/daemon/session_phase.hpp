// The teaching session's phase, as GET /status reports it (docs/api.md).
#pragma once

#include <string_view>

namespace grasp::daemon {

enum class SessionPhase {
    waiting_for_localisers,  // from start-up until both localisers say they are ready
    teaching,                // the tool's saves are taken
    stopped,                 // paused through POST /session/stop; the tool waits for the server
    stopping,                // a signal or a fatal error: the daemon is ending
};

// The name the API gives the phase ("waiting_for_localisers", ...).
std::string_view to_string(SessionPhase phase);

}  // namespace grasp::daemon
