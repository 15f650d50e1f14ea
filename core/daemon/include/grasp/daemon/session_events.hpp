// What the teaching session tells the world (docs/api.md, "Every kind of event"): each kind named once here, as
// GStreamer names its message types (GstMessageType and gst_message_type_get_name). The GUI's copy of the names is
// hosts/web-gui/src/events.js; a test holds both, and docs/api.md's table, equal to this list.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <iterator>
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

// Every kind with its name on the wire, in the enum's order: the one list the session, the GUI's table and
// docs/api.md are held to.
struct SessionEventName {
    SessionEvent kind;
    const char* name;
};
inline constexpr SessionEventName session_event_names[] = {
    {SessionEvent::ready, "ready"},
    {SessionEvent::resumed, "resumed"},
    {SessionEvent::tool_connected, "tool_connected"},
    {SessionEvent::tool_lost, "tool_lost"},
    {SessionEvent::tool_state, "tool_state"},
    {SessionEvent::tool_refused, "tool_refused"},
    {SessionEvent::tool_test, "tool_test"},
    {SessionEvent::tool_configured, "tool_configured"},
    {SessionEvent::save_requested, "save_requested"},
    {SessionEvent::grasp_taught, "grasp_taught"},
    {SessionEvent::save_refused, "save_refused"},
    {SessionEvent::grasp_removed, "grasp_removed"},
    {SessionEvent::cancel_refused, "cancel_refused"},
    {SessionEvent::answer_resent, "answer_resent"},
    {SessionEvent::answer_recovered, "answer_recovered"},
    {SessionEvent::answer_lost, "answer_lost"},
    {SessionEvent::export_failed, "export_failed"},
    {SessionEvent::export_recovered, "export_recovered"},
    {SessionEvent::journal_problem, "journal_problem"},
};

static_assert(
    [] {
        for (std::size_t i = 0; i < std::size(session_event_names); ++i) {
            if (static_cast<std::size_t>(session_event_names[i].kind) != i) return false;
        }
        return true;
    }(),
    "session_event_names lists the kinds in the enum's order");

// The kind's name on the wire ("grasp_taught").
constexpr const char* name_of(SessionEvent kind) { return session_event_names[static_cast<std::size_t>(kind)].name; }

// Where the session's events go: graspd's event hub (web::EventHub, through daemon/hub_session_events.hpp), or a
// test's record of them. Called on the daemon's event loop only.
class SessionEvents {
public:
    virtual ~SessionEvents() = default;
    // `text` is for people (and the log); `data` carries the kind's members (docs/api.md).
    virtual void announce(SessionEvent kind, const std::string& text, nlohmann::json data) = 0;
};

}  // namespace grasp::daemon
