// What the teaching session tells the world (docs/api.md, "Every kind of event"): each kind named once here, as
// GStreamer names its message types (GstMessageType and gst_message_type_get_name). The GUI's copy of the names is
// hosts/web-gui/src/events.js; a test holds both, and docs/api.md's table, equal to this list.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace grasp::daemon {

enum class SessionEvent {
    ready,
    resumed,
    tool_connected,
    tool_lost,
    tool_state,
    tool_refused,
    tool_test,
    tool_configured,
    save_requested,
    grasp_taught,
    save_refused,
    grasp_removed,
    cancel_refused,
    answer_resent,
    answer_recovered,
    answer_lost,
    export_failed,
    export_recovered,
    journal_problem,
};

inline constexpr SessionEvent all_session_events[] = {
    SessionEvent::ready,           SessionEvent::resumed,         SessionEvent::tool_connected,
    SessionEvent::tool_lost,       SessionEvent::tool_state,      SessionEvent::tool_refused,
    SessionEvent::tool_test,       SessionEvent::tool_configured, SessionEvent::save_requested,
    SessionEvent::grasp_taught,    SessionEvent::save_refused,    SessionEvent::grasp_removed,
    SessionEvent::cancel_refused,  SessionEvent::answer_resent,   SessionEvent::answer_recovered,
    SessionEvent::answer_lost,     SessionEvent::export_failed,   SessionEvent::export_recovered,
    SessionEvent::journal_problem,
};

// The kind's name on the wire ("grasp_taught").
const char* name_of(SessionEvent kind);

// Where the session's events go: graspd's event hub (web::EventHub, through daemon/hub_session_events.hpp), or a
// test's record of them. Called on the daemon's event loop only.
class SessionEvents {
public:
    virtual ~SessionEvents() = default;
    // `text` is for people (and the log); `data` carries the kind's members (docs/api.md).
    virtual void announce(SessionEvent kind, const std::string& text, nlohmann::json data) = 0;
};

}  // namespace grasp::daemon
