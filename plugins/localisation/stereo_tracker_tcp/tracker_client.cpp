#include "tracker_client.hpp"

#include <algorithm>

namespace stereo_tracker {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {
std::chrono::steady_clock::duration seconds(double s) {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

TrackerClient::TrackerClient(Settings settings) :
    settings_(std::move(settings)), backoff_s_(settings_.reconnect_min_s) {
    connect();
    watch();
    thread_ = std::thread([this] { io_.run(); });
}

TrackerClient::~TrackerClient() {
    io_.stop();
    thread_.join();
}

void TrackerClient::connect() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        last_heard_ = Clock::now();  // connecting and the hello share the heartbeat timeout
    }
    boost::system::error_code error;
    const auto address = asio::ip::make_address(settings_.host, error);
    if (error) {  // a name: resolve it (once per attempt, so a changed DNS entry is followed)
        tcp::resolver resolver(io_);
        const auto found = resolver.resolve(settings_.host, std::to_string(settings_.port), error);
        if (error || found.empty()) {
            drop("cannot resolve '" + settings_.host + "': " + error.message());
            return;
        }
        socket_.async_connect(*found.begin(), [this](boost::system::error_code e) { on_connected(e); });
        return;
    }
    socket_.async_connect(tcp::endpoint(address, settings_.port),
                          [this](boost::system::error_code e) { on_connected(e); });
}

void TrackerClient::on_connected(boost::system::error_code error) {
    if (error == asio::error::operation_aborted) return;
    if (error) return drop("cannot connect: " + error.message());
    read();
}

void TrackerClient::read() {
    asio::async_read_until(socket_, input_, '\n', [this](boost::system::error_code error, std::size_t n) {
        if (error == asio::error::operation_aborted) return;  // we closed it, and said why
        if (error == asio::error::not_found) {                // the buffer's limit reached without a newline
            return drop("protocol error: a line longer than " + std::to_string(tracker::max_line_bytes) + " bytes");
        }
        if (error) return drop(error == asio::error::eof ? "the tracker closed the connection" : error.message());
        std::string line(asio::buffers_begin(input_.data()), asio::buffers_begin(input_.data()) + n - 1);
        input_.consume(n);
        handle(line);
        if (socket_.is_open()) read();
    });
}

void TrackerClient::handle(const std::string& line) {
    try {
        const nlohmann::json m = tracker::parse_line(line);
        const std::string type = tracker::type_of(m);
        std::lock_guard<std::mutex> lock(mutex_);
        last_heard_ = Clock::now();
        if (type == "hello") {
            const tracker::Hello hello = tracker::decode_hello(m);
            if (hello.protocol != tracker::protocol_version) {
                throw tracker::ProtocolError("the server speaks protocol " + std::to_string(hello.protocol) +
                                             ", this client " + std::to_string(tracker::protocol_version));
            }
            connected_ = true;
            ++generation_;
            backoff_s_ = settings_.reconnect_min_s;
        } else if (type == "pose_reply") {
            tracker::PoseReply reply = tracker::decode_pose_reply(m);
            if (awaited_.count(reply.id)) answers_[reply.id] = std::move(reply);
            answered_.notify_all();
        } else if (type == "error") {
            const tracker::ErrorReply error = tracker::decode_error(m);
            if (awaited_.count(error.id)) {
                answers_[error.id] = RequestError{RequestError::Kind::refused, error.code + ": " + error.message};
            }
            answered_.notify_all();
        }
    } catch (const std::exception& e) {
        drop(std::string("protocol error: ") + e.what());
    }
}

void TrackerClient::send(std::string line) {
    asio::post(io_, [this, line = std::move(line)]() mutable {
        if (!socket_.is_open()) return;
        output_.push_back(std::move(line) + "\n");
        if (output_.size() == 1) write();
    });
}

void TrackerClient::write() {
    asio::async_write(socket_, asio::buffer(output_.front()), [this](boost::system::error_code error, std::size_t) {
        if (error == asio::error::operation_aborted) return;
        if (error) return drop("write failed: " + error.message());
        output_.pop_front();
        if (!output_.empty()) write();
    });
}

void TrackerClient::drop(const std::string& why) {
    boost::system::error_code ignored;
    socket_.close(ignored);
    output_.clear();
    input_.consume(input_.size());
    {
        std::lock_guard<std::mutex> lock(mutex_);
        connected_ = false;
        last_failure_ = why;
        ++generation_;
        answered_.notify_all();
    }
    retry_.expires_after(seconds(backoff_s_));
    backoff_s_ = std::min(backoff_s_ * 2.0, settings_.reconnect_max_s);
    retry_.async_wait([this](boost::system::error_code error) {
        if (!error) connect();
    });
}

void TrackerClient::watch() {
    watchdog_.expires_after(std::chrono::milliseconds(50));
    watchdog_.async_wait([this](boost::system::error_code error) {
        if (error) return;
        bool silent = false, hello_missing = false;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            silent = socket_.is_open() && Clock::now() - last_heard_ > seconds(settings_.heartbeat_timeout_s);
            hello_missing = silent && !connected_;
        }
        if (silent) {
            drop((hello_missing ? "no hello from the server within " : "no heartbeat for ") +
                 std::to_string(settings_.heartbeat_timeout_s).substr(0, 4) + " s");
        } else if (socket_.is_open() && ++watch_ticks_ % 5 == 0) {
            send(tracker::encode(tracker::Heartbeat{}));  // every 250 ms: the server may watch us as we watch it
        }
        watch();
    });
}

std::optional<std::string> TrackerClient::not_ready_reason() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (connected_) return std::nullopt;
    return "not connected to the tracker at " + endpoint() + " (" + last_failure_ + "; retrying)";
}

std::variant<tracker::PoseReply, RequestError> TrackerClient::request(const std::string& marker, double window_s,
                                                                      double timeout_s,
                                                                      const std::function<bool()>& cancelled) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!connected_) {
        return RequestError{RequestError::Kind::not_connected,
                            "not connected to the tracker at " + endpoint() + " (" + last_failure_ + ")"};
    }
    const uint64_t id = next_id_++;
    const uint64_t generation = generation_;
    awaited_.insert(id);
    struct Forget {  // however the wait ends, a late answer is not kept
        TrackerClient& client;
        uint64_t id;
        ~Forget() {
            client.awaited_.erase(id);
            client.answers_.erase(id);
        }
    } forget{*this, id};
    lock.unlock();
    send(tracker::encode(tracker::PoseRequest{id, marker, window_s}));
    lock.lock();
    const auto deadline = Clock::now() + seconds(timeout_s);
    for (;;) {
        if (auto it = answers_.find(id); it != answers_.end()) {
            auto answer = std::move(it->second);
            answers_.erase(it);
            return answer;
        }
        if (generation_ != generation) {
            return RequestError{RequestError::Kind::not_connected,
                                "the link to the tracker at " + endpoint() + " dropped: " + last_failure_};
        }
        if (cancelled && cancelled()) return RequestError{RequestError::Kind::cancelled, "cancelled by the host"};
        if (Clock::now() >= deadline) {
            return RequestError{RequestError::Kind::timeout, "no answer from the tracker at " + endpoint() + " in " +
                                                                 std::to_string(timeout_s).substr(0, 4) + " s"};
        }
        answered_.wait_for(lock, std::chrono::milliseconds(50));
    }
}

}  // namespace stereo_tracker
