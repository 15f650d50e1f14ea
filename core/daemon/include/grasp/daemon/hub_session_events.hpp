// The session's events published on graspd's event hub: logged, kept in the backlog and sent to every subscriber.
#pragma once

#include <grasp/daemon/session_events.hpp>
#include <grasp/web/event_hub.hpp>

namespace grasp::daemon {

class HubSessionEvents final : public SessionEvents {
public:
    explicit HubSessionEvents(web::EventHub& hub) : hub_(hub) {}
    void announce(SessionEvent kind, const std::string& text, nlohmann::json data) override {
        hub_.announce(name_of(kind), text, std::move(data));
    }

private:
    web::EventHub& hub_;
};

}  // namespace grasp::daemon
