// tracker-sim: a stereo tracking server that speaks docs/protocol/stereo-tracker.md, for tests and the demo. Markers
// hold still (with noise) or move at a set velocity or on a random walk; a client may steer it with the simulator's
// own messages (sim_set, sim_drop, sim_mute), so a scripted operator can move the tool, and a test can cut the
// link and bring it back. One Asio event loop, no threads.
#include "grasp/geometry/pose_json.hpp"
#include "grasp/tracker/tracker_protocol.hpp"

#include <CLI/CLI.hpp>
#include <grasp/cli/checks.hpp>
#include <boost/asio.hpp>

#include <chrono>
#include <cstdio>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>

namespace {

namespace asio = boost::asio;
using asio::ip::tcp;
using grasp::geometry::Pose;
using nlohmann::json;
namespace tracker = grasp::tracker;
using Clock = std::chrono::steady_clock;

struct Options {
    std::string address = "127.0.0.1";
    unsigned short port = 0;
    double rate_hz = 60.0, heartbeat_s = 0.2;
    std::vector<std::string> markers{"tool"};
    std::string pose = "0 0 0 0 0 0 1";
    double noise_mm = 0.1, noise_deg = 0.02, random_walk_mm_s = 0.0;
    unsigned seed = 1;
};

struct Marker {
    Pose pose;
    bool visible = true;
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, about the world axes
};

class Server;

class Session : public std::enable_shared_from_this<Session> {
public:
    Session(tcp::socket socket, Server& server) : socket_(std::move(socket)), server_(server) {}
    void start();
    void send(const std::string& line);
    void close();
    bool open() const { return socket_.is_open(); }

private:
    void read();
    void write();

    tcp::socket socket_;
    Server& server_;
    asio::streambuf input_{tracker::max_line_bytes};
    std::deque<std::string> output_;
};

struct Pending {
    std::weak_ptr<Session> session;
    tracker::PoseRequest request;
    Clock::time_point until;
    std::vector<tracker::Sample> samples;
};

class Server {
public:
    Server(asio::io_context& io, const Options& options) :
        options_(options), acceptor_(io), sampler_(io), heartbeat_(io), reopen_(io), random_(options.seed) {
        for (const std::string& name : options.markers)
            markers_[name].pose = grasp::geometry::pose_from_text(options.pose, "--pose");
    }

    unsigned short listen(unsigned short port) {
        const tcp::endpoint endpoint(asio::ip::make_address(options_.address), port);
        acceptor_.open(endpoint.protocol());
        acceptor_.set_option(tcp::acceptor::reuse_address(true));
        acceptor_.bind(endpoint);
        acceptor_.listen();
        port_ = acceptor_.local_endpoint().port();
        accept();
        return port_;
    }

    void run_timers() {
        sample_tick();
        heartbeat_tick();
    }

    void handle(const std::shared_ptr<Session>& session, const std::string& line);
    void forget(const std::shared_ptr<Session>& session) { sessions_.erase(session); }

private:
    void accept() {
        acceptor_.async_accept([this](boost::system::error_code error, tcp::socket socket) {
            if (error) return;  // closed by a drop
            auto session = std::make_shared<Session>(std::move(socket), *this);
            sessions_.insert(session);
            tracker::Hello hello;
            hello.server = "tracker-sim 1.0";
            hello.heartbeat_s = options_.heartbeat_s;
            hello.rate_hz = options_.rate_hz;
            for (const auto& [name, marker] : markers_) hello.markers.push_back(name);
            if (!muted(Clock::now())) session->send(tracker::encode(hello));  // a hung server says nothing at all
            session->start();
            accept();
        });
    }

    // `q` turned by the rotation vector `turn` (radians, world axes).
    static Eigen::Quaterniond turned(const Eigen::Quaterniond& q, const Eigen::Vector3d& turn) {
        if (turn.norm() == 0.0) return q;
        return (Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * q).normalized();
    }

    double now_s() const { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

    tracker::Sample observe(const Marker& m) {
        std::normal_distribution<double> position_noise(0.0, options_.noise_mm / 1000.0);
        std::normal_distribution<double> angle_noise(0.0, grasp::geometry::degrees_to_radians(options_.noise_deg));
        tracker::Sample s;
        s.time_s = now_s();
        s.pose.position = m.pose.position +
                          Eigen::Vector3d(position_noise(random_), position_noise(random_), position_noise(random_));
        s.pose.orientation = turned(m.pose.orientation,
                                    Eigen::Vector3d(angle_noise(random_), angle_noise(random_), angle_noise(random_)));
        s.quality = 0.97;
        return s;
    }

    void sample_tick() {
        const double dt = 1.0 / options_.rate_hz;
        std::normal_distribution<double> walk(0.0, options_.random_walk_mm_s / 1000.0 * std::sqrt(dt));
        for (auto& [name, m] : markers_) {
            m.pose.position += m.velocity * dt;
            if (options_.random_walk_mm_s > 0) {
                m.pose.position += Eigen::Vector3d(walk(random_), walk(random_), walk(random_));
            }
            m.pose.orientation = turned(m.pose.orientation, m.angular_velocity * dt);
        }
        const auto now = Clock::now();
        for (auto it = pending_.begin(); it != pending_.end();) {
            const Marker& m = markers_[it->request.marker];
            if (m.visible) it->samples.push_back(observe(m));
            if (now >= it->until && !it->samples.empty() && !muted(now)) {
                reply(*it);
                it = pending_.erase(it);
            } else if (now >= it->until + std::chrono::seconds(1) && !muted(now)) {  // never seen in the window
                if (auto session = it->session.lock()) {
                    session->send(tracker::encode(
                        tracker::ErrorReply{it->request.id, "not_visible",
                                            "marker '" + it->request.marker + "' was not visible during the window"}));
                }
                it = pending_.erase(it);
            } else {
                ++it;
            }
        }
        sampler_.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt)));
        sampler_.async_wait([this](boost::system::error_code error) {
            if (!error) sample_tick();
        });
    }

    void reply(const Pending& p) {
        auto session = p.session.lock();
        if (!session) return;
        tracker::PoseReply reply{p.request.id, p.request.marker, p.samples};
        if (p.request.window_s == 0.0) reply.samples.erase(reply.samples.begin(), reply.samples.end() - 1);
        session->send(tracker::encode(reply));
    }

    void heartbeat_tick() {
        if (!muted(Clock::now())) {
            const std::string beat = tracker::encode(tracker::Heartbeat{now_s()});
            for (const auto& session : sessions_) session->send(beat);
        }
        heartbeat_.expires_after(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.heartbeat_s)));
        heartbeat_.async_wait([this](boost::system::error_code error) {
            if (!error) heartbeat_tick();
        });
    }

    bool muted(Clock::time_point now) const { return now < muted_until_; }

    // Closes every connection and stops listening for `seconds`: a tracker restarting.
    void drop(double seconds) {
        acceptor_.close();
        for (const auto& session : std::set<std::shared_ptr<Session>>(sessions_)) session->close();
        sessions_.clear();
        pending_.clear();
        std::printf("DROPPED %.3f\n", seconds);
        reopen_.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
        reopen_.async_wait([this](boost::system::error_code error) {
            if (error) return;
            listen(port_);
            std::printf("LISTENING %u\n", port_);
        });
    }

    void control(const json& m);

    Options options_;
    tcp::acceptor acceptor_;
    asio::steady_timer sampler_, heartbeat_, reopen_;
    std::mt19937 random_;
    unsigned short port_ = 0;
    std::map<std::string, Marker> markers_;
    std::set<std::shared_ptr<Session>> sessions_;
    std::vector<Pending> pending_;
    Clock::time_point muted_until_{};
};

void Session::start() { read(); }

void Session::read() {
    asio::async_read_until(socket_, input_, '\n',
                           [self = shared_from_this()](boost::system::error_code error, std::size_t n) {
                               if (error) {
                                   self->server_.forget(self);
                                   return;
                               }
                               std::string line(asio::buffers_begin(self->input_.data()),
                                                asio::buffers_begin(self->input_.data()) + n - 1);
                               self->input_.consume(n);
                               self->server_.handle(self, line);
                               if (self->open()) self->read();
                           });
}

void Session::send(const std::string& line) {
    if (!socket_.is_open()) return;
    output_.push_back(line + "\n");
    if (output_.size() == 1) write();
}

void Session::write() {
    asio::async_write(socket_, asio::buffer(output_.front()),
                      [self = shared_from_this()](boost::system::error_code error, std::size_t) {
                          if (error) {
                              self->close();
                              return;
                          }
                          self->output_.pop_front();
                          if (!self->output_.empty()) self->write();
                      });
}

void Session::close() {
    boost::system::error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
}

void Server::handle(const std::shared_ptr<Session>& session, const std::string& line) {
    try {
        const json m = tracker::parse_line(line);
        const std::string type = tracker::type_of(m);
        if (type == "heartbeat") return;
        if (type == "pose_request") {
            const tracker::PoseRequest request = tracker::decode_pose_request(m);
            if (!markers_.count(request.marker)) {
                session->send(tracker::encode(
                    tracker::ErrorReply{request.id, "unknown_marker", "no marker named '" + request.marker + "'"}));
                return;
            }
            const auto window =
                std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(request.window_s));
            pending_.push_back({session, request, Clock::now() + window, {}});
            return;
        }
        if (type.rfind("sim_", 0) == 0) {
            control(m);
            return;
        }
        throw tracker::ProtocolError("unknown message type '" + type + "'");
    } catch (const std::exception& e) {
        session->send(tracker::encode(tracker::ErrorReply{0, "bad_request", e.what()}));
    }
}

void Server::control(const json& m) {
    const std::string type = tracker::type_of(m);
    if (type == "sim_set") {
        const std::string name = m.value("marker", "tool");
        Marker& marker = markers_[name];
        if (m.contains("position")) marker.pose = tracker::decode_pose(m, "sim_set");
        if (m.contains("visible")) marker.visible = m["visible"].get<bool>();
        if (m.contains("velocity")) {
            const auto v = m["velocity"].get<std::vector<double>>();
            if (v.size() != 3) throw tracker::ProtocolError("sim_set: 'velocity' must be [vx, vy, vz] in m/s");
            marker.velocity = {v[0], v[1], v[2]};
        }
        if (m.contains("angular_velocity")) {
            const auto w = m["angular_velocity"].get<std::vector<double>>();
            if (w.size() != 3)
                throw tracker::ProtocolError("sim_set: 'angular_velocity' must be [wx, wy, wz] in rad/s");
            marker.angular_velocity = {w[0], w[1], w[2]};
        }
    } else if (type == "sim_drop") {
        drop(m.value("seconds", 1.0));
    } else if (type == "sim_mute") {
        muted_until_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(m.value("seconds", 1.0)));
    } else {
        throw tracker::ProtocolError("unknown simulator control '" + type + "' (sim_set, sim_drop, sim_mute)");
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    Options options;
    CLI::App app{"tracker-sim: a stereo tracking server (docs/protocol/stereo-tracker.md) with simulated markers"};
    app.add_option("--address", options.address, "address to listen on")->capture_default_str();
    app.add_option("--port", options.port, "TCP port; 0 picks a free one (printed as LISTENING <port>)")
        ->check(grasp::cli::whole_number<unsigned short>(0))
        ->capture_default_str();
    app.add_option("--rate", options.rate_hz, "samples per second")
        ->check(CLI::Range(1.0, 1000.0))
        ->capture_default_str();
    app.add_option("--heartbeat", options.heartbeat_s, "seconds between heartbeats")
        ->check(CLI::Range(0.01, 10.0))
        ->capture_default_str();
    app.add_option("--marker", options.markers, "marker names")->capture_default_str();
    app.add_option("--pose", options.pose, "initial pose of every marker: x y z qx qy qz qw")->capture_default_str();
    app.add_option("--noise-mm", options.noise_mm, "position noise, standard deviation")
        ->check(grasp::cli::non_negative_number())
        ->capture_default_str();
    app.add_option("--noise-deg", options.noise_deg, "rotation noise, standard deviation")
        ->check(grasp::cli::non_negative_number())
        ->capture_default_str();
    app.add_option("--random-walk", options.random_walk_mm_s, "random walk of every marker, mm per √s")
        ->check(grasp::cli::non_negative_number())
        ->capture_default_str();
    app.add_option("--seed", options.seed, "random seed")
        ->check(grasp::cli::whole_number<unsigned>(0))
        ->capture_default_str();
    if (const auto stop = grasp::cli::parse_command_line(app, argc, argv)) return *stop;
    try {
        asio::io_context io;
        Server server(io, options);
        const unsigned short port = server.listen(options.port);
        std::printf("LISTENING %u\n", port);
        server.run_timers();
        asio::signal_set signals(io, SIGINT, SIGTERM);
        signals.async_wait([&](boost::system::error_code, int) { io.stop(); });
        io.run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tracker-sim: %s\n", e.what());
        return 1;
    }
}
