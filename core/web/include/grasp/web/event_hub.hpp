// graspd's event stream: what happened (taught grasps, tool states, link losses, every log line), numbered, kept in
// a bounded backlog for GET /events and handed to each WebSocket subscriber. Used on the event loop only.
#pragma once

#include <nlohmann/json.hpp>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace spdlog::sinks {
class sink;
}
namespace boost::asio {
class io_context;
}

namespace grasp::web {

class EventHub {
public:
    using Subscriber = std::function<void(const nlohmann::json&)>;

    explicit EventHub(std::size_t backlog_size = 200) : backlog_size_(backlog_size) {}

    // Adds "seq" (from 1) and "time" (Unix seconds), keeps it and gives it to every subscriber.
    void publish(nlohmann::json event);
    // Logs "<kind>: <text>" and publishes `data` with "event": kind and "message": text.
    void announce(const std::string& kind, const std::string& text, nlohmann::json data = nlohmann::json::object());
    const std::deque<nlohmann::json>& backlog() const { return backlog_; }

    std::size_t subscribe(Subscriber subscriber);
    void unsubscribe(std::size_t id);
    // How many listen now (the GUI's windows, other clients of the event stream).
    std::size_t subscribers() const { return subscribers_.size(); }

private:
    std::size_t backlog_size_;
    std::deque<nlohmann::json> backlog_;
    std::map<std::size_t, Subscriber> subscribers_;
    std::size_t next_id_ = 1;
    uint64_t next_seq_ = 1;
};

// An spdlog sink that publishes each log line (info and above) as {"event": "log", "level", "message"}: log calls
// come from any thread, so it posts to the event loop. The hub and the loop must outlive the sink's use.
std::shared_ptr<spdlog::sinks::sink> make_event_log_sink(boost::asio::io_context& io, EventHub& hub);

}  // namespace grasp::web
