#include <grasp/daemon/session_events.hpp>

namespace grasp::daemon {

const char* name_of(SessionEvent kind) {
    switch (kind) {
    case SessionEvent::ready:
        return "ready";
    case SessionEvent::resumed:
        return "resumed";
    case SessionEvent::tool_connected:
        return "tool_connected";
    case SessionEvent::tool_lost:
        return "tool_lost";
    case SessionEvent::tool_state:
        return "tool_state";
    case SessionEvent::tool_refused:
        return "tool_refused";
    case SessionEvent::tool_test:
        return "tool_test";
    case SessionEvent::tool_configured:
        return "tool_configured";
    case SessionEvent::save_requested:
        return "save_requested";
    case SessionEvent::grasp_taught:
        return "grasp_taught";
    case SessionEvent::save_refused:
        return "save_refused";
    case SessionEvent::grasp_removed:
        return "grasp_removed";
    case SessionEvent::cancel_refused:
        return "cancel_refused";
    case SessionEvent::answer_resent:
        return "answer_resent";
    case SessionEvent::answer_recovered:
        return "answer_recovered";
    case SessionEvent::answer_lost:
        return "answer_lost";
    case SessionEvent::export_failed:
        return "export_failed";
    case SessionEvent::export_recovered:
        return "export_recovered";
    case SessionEvent::journal_problem:
        return "journal_problem";
    }
    return "?";
}

}  // namespace grasp::daemon
