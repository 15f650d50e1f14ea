// A client of a stereo tracking server (docs/protocol/stereo-tracker.md) that keeps itself connected: it connects on
// a thread of its own, watches the server's heartbeat, and reconnects with backoff when the link drops or goes quiet.
// Requests are answered from any thread, bounded by a timeout.
#pragma once

#include "grasp/tracker/tracker_protocol.hpp"

#include <boost/asio.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <set>
#include <thread>
#include <variant>

namespace stereo_tracker {

namespace tracker = grasp::tracker;

struct Settings {
    std::string host = "127.0.0.1";
    unsigned short port = 7020;
    double heartbeat_timeout_s = 1.0;
    double reconnect_min_s = 0.1, reconnect_max_s = 2.0;
};

// Why a request failed: not connected (or the heartbeat stopped), the server said no, or no answer in time.
struct RequestError {
    enum class Kind { not_connected, refused, timeout, cancelled } kind;
    std::string message;
};

class TrackerClient {
public:
    explicit TrackerClient(Settings settings);
    ~TrackerClient();
    TrackerClient(const TrackerClient&) = delete;
    TrackerClient& operator=(const TrackerClient&) = delete;

    // Empty when connected with a fresh heartbeat; else why not.
    std::optional<std::string> not_ready_reason() const;

    // Asks for `marker` over `window_s` and waits up to `timeout_s` for the reply; `cancelled` is polled.
    std::variant<tracker::PoseReply, RequestError> request(const std::string& marker, double window_s, double timeout_s,
                                                           const std::function<bool()>& cancelled);

    std::string endpoint() const { return settings_.host + ":" + std::to_string(settings_.port); }

private:
    using Clock = std::chrono::steady_clock;
    void connect();
    void on_connected(boost::system::error_code error);
    void read();
    void handle(const std::string& line);
    void write();
    void send(std::string line);
    void drop(const std::string& why);
    void watch();

    Settings settings_;
    boost::asio::io_context io_;
    boost::asio::ip::tcp::socket socket_{io_};
    boost::asio::steady_timer retry_{io_}, watchdog_{io_};
    boost::asio::streambuf input_{tracker::max_line_bytes};
    std::deque<std::string> output_;
    double backoff_s_;
    std::thread thread_;

    mutable std::mutex mutex_;  // guards what request() shares with the I/O thread
    std::condition_variable answered_;
    bool connected_ = false;   // the hello has arrived
    uint64_t generation_ = 0;  // counts connections, so a request knows its link went away
    Clock::time_point last_heard_{};
    std::string last_failure_ = "not connected yet";
    uint64_t next_id_ = 1;
    std::set<uint64_t> awaited_;  // answers to other ids (a request that timed out) are dropped
    std::map<uint64_t, std::variant<tracker::PoseReply, RequestError>> answers_;
    unsigned watch_ticks_ = 0;
};

}  // namespace stereo_tracker
