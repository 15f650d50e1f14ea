#include <grasp/daemon/session_phase.hpp>

namespace grasp::daemon {

std::string_view to_string(SessionPhase phase) {
    switch (phase) {
    case SessionPhase::waiting_for_localisers:
        return "waiting_for_localisers";
    case SessionPhase::teaching:
        return "teaching";
    case SessionPhase::stopped:
        return "stopped";
    case SessionPhase::stopping:
        return "stopping";
    }
    return "unknown";
}

}  // namespace grasp::daemon
