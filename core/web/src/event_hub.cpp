#include <grasp/web/event_hub.hpp>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <mutex>

namespace grasp::web {

void EventHub::publish(nlohmann::json event) {
    event["seq"] = next_seq_++;
    event["time"] = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    backlog_.push_back(event);
    if (backlog_.size() > backlog_size_) backlog_.pop_front();
    // A subscriber may unsubscribe (a closed stream) while it is called.
    for (auto it = subscribers_.begin(); it != subscribers_.end();) {
        const auto current = it++;
        current->second(event);
    }
}

void EventHub::announce(const std::string& kind, const std::string& text, nlohmann::json data) {
    spdlog::info("{}: {}", kind, text);
    data["event"] = kind;
    data["message"] = text;
    publish(std::move(data));
}

std::size_t EventHub::subscribe(Subscriber subscriber) {
    subscribers_.emplace(next_id_, std::move(subscriber));
    return next_id_++;
}

void EventHub::unsubscribe(std::size_t id) { subscribers_.erase(id); }

namespace {

class EventLogSink final : public spdlog::sinks::base_sink<std::mutex> {
public:
    EventLogSink(boost::asio::io_context& io, EventHub& hub) : io_(io), hub_(hub) { set_level(spdlog::level::info); }

protected:
    void sink_it_(const spdlog::details::log_msg& message) override {
        nlohmann::json event{{"event", "log"},
                             {"level", std::string(spdlog::level::to_string_view(message.level).data(),
                                                   spdlog::level::to_string_view(message.level).size())},
                             {"message", std::string(message.payload.data(), message.payload.size())}};
        boost::asio::post(io_, [&hub = hub_, event = std::move(event)]() mutable { hub.publish(std::move(event)); });
    }
    void flush_() override {}

private:
    boost::asio::io_context& io_;
    EventHub& hub_;
};

}  // namespace

std::shared_ptr<spdlog::sinks::sink> make_event_log_sink(boost::asio::io_context& io, EventHub& hub) {
    return std::make_shared<EventLogSink>(io, hub);
}

}  // namespace grasp::web
