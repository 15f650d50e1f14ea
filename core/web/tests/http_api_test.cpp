// The API layer over a real TCP socket on a loopback port: routing to the handler, refusals it makes itself
// (authentication, bodies that are not JSON objects, oversized bodies, handler exceptions) and the WebSocket stream.
#include <grasp/web/event_hub.hpp>
#include <grasp/web/http_api.hpp>
#include <grasp/web/routes.hpp>
#include <grasp/web/http_client.hpp>
#include <grasp/web/web_assets.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <future>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>
#include <thread>

namespace {

namespace asio = boost::asio;
namespace http = boost::beast::http;
namespace websocket = boost::beast::websocket;
using grasp::web::ApiResponse;
using grasp::web::http_call;
using grasp::web::Responder;
using nlohmann::json;

// Echoes what it was asked, or fails in the way the path names.
class EchoHandler final : public grasp::web::ApiHandler {
public:
    explicit EchoHandler(asio::io_context& io) : io_(io) {}
    void handle(const std::string& method, const std::string& path, const json& body, Responder respond) override {
        ++calls;
        if (path == "/throws") throw std::runtime_error("the handler broke");
        json echo{{"method", method}, {"path", path}, {"body", body}};
        if (path == "/later") {  // answered from a later turn of the loop, as the daemon's workers do
            asio::post(io_, [respond, echo] { respond({202, echo}); });
            return;
        }
        respond({200, echo});
    }
    int calls = 0;

private:
    asio::io_context& io_;
};

// An API on a free port, its loop on a thread of its own.
class Api : public ::testing::Test {
protected:
    void start(const std::string& token = "", const grasp::web::WebAssets* web = nullptr) {
        api = std::make_unique<grasp::web::HttpApi>(io, "127.0.0.1", 0, token, handler, events, web);
        loop = std::thread([this] { io.run(); });
    }
    void TearDown() override {
        asio::post(io, [this] { api->close(); });
        work.reset();
        io.stop();
        if (loop.joinable()) loop.join();
    }
    unsigned short port() const { return api->port(); }

    asio::io_context io;
    std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work{asio::make_work_guard(io)};
    EchoHandler handler{io};
    grasp::web::EventHub events;
    std::unique_ptr<grasp::web::HttpApi> api;
    std::thread loop;
};

TEST_F(Api, TheHandlerGetsTheMethodThePathWithoutItsQueryAndTheBody) {
    start();
    const auto reply = http_call(port(), "POST", "/select?verbose=1", R"({"top_k": 3})");
    EXPECT_EQ(reply.status, 200u);
    EXPECT_EQ(reply.body["method"], "POST");
    EXPECT_EQ(reply.body["path"], "/select");
    EXPECT_EQ(reply.body["body"], json({{"top_k", 3}}));
    const auto empty = http_call(port(), "GET", "/status");
    EXPECT_EQ(empty.body["body"], json::object()) << "no body is an empty object";
    EXPECT_EQ(http_call(port(), "GET", "/later").status, 202u);
}

TEST_F(Api, BodiesThatAreNotJsonObjectsAreRefusedBeforeTheHandler) {
    start();
    const auto broken = http_call(port(), "POST", "/select", "{\"top_k\": ");
    EXPECT_EQ(broken.status, 400u);
    EXPECT_EQ(broken.body["error"], "the body is not valid JSON");
    const auto list = http_call(port(), "POST", "/select", "[1, 2]");
    EXPECT_EQ(list.status, 400u);
    EXPECT_EQ(list.body["error"], "the body must be a JSON object");
    EXPECT_EQ(handler.calls, 0);
}

// 120,000 nested lists in 234 KB: nlohmann parses that, and a handler that copied a member (graspd's
// /tool/configure did) recursed off the end of the stack. Refused at the parser, before any handler sees it.
TEST_F(Api, ABodyNestedDeeperThanAnyRequestIsRefusedBeforeTheHandler) {
    start();
    const std::string deep = "{\"hold_ms\": " + std::string(120000, '[') + std::string(120000, ']') + "}";
    const auto refused = http_call(port(), "POST", "/tool/configure", deep);
    EXPECT_EQ(refused.status, 400u);
    EXPECT_EQ(refused.body["error"], "the body is nested deeper than 64 levels");
    EXPECT_EQ(handler.calls, 0);
    const std::string fine = "{\"a\": " + std::string(63, '[') + std::string(63, ']') + "}";
    EXPECT_EQ(http_call(port(), "POST", "/select", fine).status, 200u) << "64 levels are a request";
    EXPECT_EQ(http_call(port(), "POST", "/select", R"({"text": "[[[[ in a string is no nesting"})").status, 200u);
}

TEST_F(Api, ABodyAnnouncedLargerThanOneMebibyteIsRefusedWithoutReadingIt) {
    start();
    asio::io_context client_io;
    boost::beast::tcp_stream stream(client_io);
    stream.connect({asio::ip::make_address("127.0.0.1"), port()});
    const std::string head =
        "POST /select HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
        "Content-Length: 2000000\r\n\r\n{";
    asio::write(stream, asio::buffer(head));
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> response;
    http::read(stream, buffer, response);
    EXPECT_EQ(response.result_int(), 413u);
    EXPECT_EQ(json::parse(response.body())["error"], "the request body is larger than 1 MiB");
    EXPECT_EQ(handler.calls, 0);
}

// Sends `raw` bytes and reads one response: its status and error, or 0 when the connection closed unanswered.
std::pair<unsigned, std::string> raw_exchange(unsigned short port, const std::string& raw) {
    asio::io_context client_io;
    boost::beast::tcp_stream stream(client_io);
    stream.connect({asio::ip::make_address("127.0.0.1"), port});
    asio::write(stream, asio::buffer(raw));
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> response;
    boost::beast::error_code error;
    http::read(stream, buffer, response, error);
    if (error) return {0, error.message()};
    return {response.result_int(), json::parse(response.body()).value("error", "")};
}

// A client that speaks broken HTTP hears why, instead of a connection that just closes.
TEST_F(Api, MalformedRequestsAreAnsweredFourHundredAndOversizedHeadersFourThirtyOne) {
    start();
    const auto two_lengths =
        raw_exchange(port(), "POST /select HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\nContent-Length: 3\r\n\r\n{}");
    EXPECT_EQ(two_lengths.first, 400u) << two_lengths.second;
    EXPECT_EQ(two_lengths.second.rfind("malformed HTTP request: ", 0), 0u) << two_lengths.second;
    const auto bad_chunk = raw_exchange(
        port(), "POST /select HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n{}\r\n0\r\n\r\n");
    EXPECT_EQ(bad_chunk.first, 400u) << bad_chunk.second;
    const auto huge_header =
        raw_exchange(port(), "GET /status HTTP/1.1\r\nHost: x\r\nX-Padding: " + std::string(20000, 'a') + "\r\n\r\n");
    EXPECT_EQ(huge_header.first, 431u) << huge_header.second;
    EXPECT_EQ(raw_exchange(port(), "GARBAGE\r\n\r\n").first, 400u);
    const auto two_hosts =
        raw_exchange(port(), "GET /status HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: evil.example\r\n\r\n");
    EXPECT_EQ(two_hosts.first, 400u) << "the first would have won";
    EXPECT_EQ(two_hosts.second, "a request carries one Host header");
    EXPECT_EQ(handler.calls, 0);
    EXPECT_EQ(http_call(port(), "GET", "/status").status, 200u) << "still serving";
}

TEST_F(Api, WithATokenEveryRequestMustCarryIt) {
    start("s3cret");
    const auto without = http_call(port(), "GET", "/status");
    EXPECT_EQ(without.status, 401u);
    EXPECT_EQ(without.body["error"], "this API needs 'Authorization: Bearer <token>' (api/token)");
    EXPECT_EQ(http_call(port(), "GET", "/status", "", "wrong").status, 401u);
    EXPECT_EQ(http_call(port(), "GET", "/status", "", "s3cret").status, 200u);
    EXPECT_EQ(handler.calls, 1);
}

TEST_F(Api, AHandlerThatThrowsIsA500AndTheApiServesOn) {
    start();
    const auto reply = http_call(port(), "GET", "/throws");
    EXPECT_EQ(reply.status, 500u);
    EXPECT_EQ(reply.body["error"], "internal error: the handler broke");
    EXPECT_EQ(http_call(port(), "GET", "/status").status, 200u);
}

TEST_F(Api, TheEventStreamSendsTheBacklogThenEachEventAsItHappens) {
    events.publish({{"event", "before"}});
    start();
    asio::io_context client_io;
    websocket::stream<boost::beast::tcp_stream> ws(client_io);
    boost::beast::get_lowest_layer(ws).connect({asio::ip::make_address("127.0.0.1"), port()});
    ws.handshake("127.0.0.1", "/events/stream");
    auto next = [&] {
        boost::beast::flat_buffer buffer;
        ws.read(buffer);
        return json::parse(boost::beast::buffers_to_string(buffer.data()));
    };
    EXPECT_EQ(next()["event"], "before");
    asio::post(io, [this] { events.publish({{"event", "after"}}); });
    const json live = next();
    EXPECT_EQ(live["event"], "after");
    EXPECT_EQ(live["seq"], 2);
    ws.close(websocket::close_code::normal);
}

TEST(Routes, PatternsMatchTheirPathsAndPlaceholdersTheirSegments) {
    using grasp::web::match_route;
    EXPECT_EQ(match_route("/status", "/status"), "");
    EXPECT_FALSE(match_route("/status", "/status/x"));
    EXPECT_EQ(match_route("/datasets/NAME", "/datasets/my%20grasps"), "my%20grasps");
    EXPECT_FALSE(match_route("/datasets/NAME", "/datasets/"));
    EXPECT_FALSE(match_route("/datasets/NAME", "/datasets/a/b")) << "NAME is one segment";
    EXPECT_FALSE(match_route("/datasets/NAME", "/datasets"));
    EXPECT_EQ(match_route("/scene/gripper_package/PATH", "/scene/gripper_package/meshes/finger.stl"),
              "meshes/finger.stl");
    EXPECT_FALSE(match_route("/localisation/ROLE", "/localisationx/tool"));
}

// Connections that ask and never read each held an answer: one client's are bounded, and the others' still served.
TEST_F(Api, OneClientsOpenConnectionsAreBoundedAndTheNextIsTold) {
    start();
    asio::io_context client_io;
    std::vector<std::unique_ptr<boost::beast::tcp_stream>> idle;
    for (int i = 0; i < 64; ++i) {
        idle.push_back(std::make_unique<boost::beast::tcp_stream>(client_io));
        idle.back()->connect({asio::ip::make_address("127.0.0.1"), port()});
    }
    // Accepted in order: the status answered on one of them shows all 64 are in.
    asio::write(*idle.back(), asio::buffer(std::string("GET /status HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")));
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> answered;
    http::read(*idle.back(), buffer, answered);
    EXPECT_EQ(answered.result_int(), 200u);
    const auto refused = raw_exchange(port(), "GET /status HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    EXPECT_EQ(refused.first, 503u);
    EXPECT_NE(refused.second.find("64 connections open"), std::string::npos) << refused.second;
    idle.pop_back();
    idle.pop_back();
    // The server notices the closes when it reads them; a retry soon after gets in.
    bool served = false;
    for (int attempt = 0; attempt < 50 && !served; ++attempt) {
        served = http_call(port(), "GET", "/status").status == 200u;
        if (!served) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(served);
}

// A subscriber that only listens (as `websocat` in docs/api.md does) is kept: pinged when idle, never closed while
// it answers. Beast's default closed such a stream after 300 s of silence.
TEST_F(Api, ASilentSubscriberIsPingedAndKeptOpen) {
    start();
    asio::io_context client_io;
    websocket::stream<boost::beast::tcp_stream> ws(client_io);
    boost::beast::get_lowest_layer(ws).connect({asio::ip::make_address("127.0.0.1"), port()});
    ws.handshake("127.0.0.1", "/events/stream");
    int pings = 0;
    ws.control_callback([&](websocket::frame_type kind, boost::beast::string_view) {
        if (kind == websocket::frame_type::ping) ++pings;
    });
    boost::beast::flat_buffer buffer;
    bool read_an_event = false;
    ws.async_read(buffer, [&](boost::beast::error_code error, std::size_t) { read_an_event = !error; });
    // Past one idle timeout and a half: a stream that was not pinged, or not kept, would be closed by now.
    client_io.run_for(grasp::web::event_stream_idle_timeout * 3 / 2);
    EXPECT_GE(pings, 2);
    asio::post(io, [this] { events.publish({{"event", "still here"}}); });
    client_io.restart();
    client_io.run_for(std::chrono::seconds(5));
    ASSERT_TRUE(read_an_event) << "the stream was closed";
    EXPECT_EQ(json::parse(boost::beast::buffers_to_string(buffer.data()))["event"], "still here");
}

// Running out of file descriptors (EMFILE) fails one accept; the API must take connections again once they are back.
TEST_F(Api, AcceptingSurvivesRunningOutOfFileDescriptors) {
#if defined(__SANITIZE_ADDRESS__)
    // UBSan's vptr check needs file descriptors of its own: with none left, every virtual call of the event loop is
    // reported as a bad object. The normal build runs this test.
    GTEST_SKIP() << "not under the sanitizers: they need the file descriptors this test exhausts";
#endif
    start();
    rlimit original{};
    ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &original), 0);
    std::size_t open_now = 0;
    for ([[maybe_unused]] const auto& fd : std::filesystem::directory_iterator("/proc/self/fd")) ++open_now;
    rlimit tight = original;
    tight.rlim_cur = open_now + 8;
    ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &tight), 0);
    std::vector<int> clients;
    for (int fd; (fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0)) >= 0;) {
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(port());
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        clients.push_back(fd);
        if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the server's accepts meet EMFILE meanwhile
    for (const int fd : clients) ::close(fd);
    ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &original), 0);
    auto later = std::async(std::launch::async, [this] { return http_call(port(), "GET", "/status").status; });
    ASSERT_EQ(later.wait_for(std::chrono::seconds(5)), std::future_status::ready) << "the API stopped accepting";
    EXPECT_EQ(later.get(), 200u);
}

TEST_F(Api, OnlyTheEventStreamIsAWebSocket) {
    start();
    asio::io_context client_io;
    websocket::stream<boost::beast::tcp_stream> ws(client_io);
    boost::beast::get_lowest_layer(ws).connect({asio::ip::make_address("127.0.0.1"), port()});
    boost::beast::error_code error;
    ws.handshake("127.0.0.1", "/status", error);
    EXPECT_EQ(error, websocket::error::upgrade_declined);
}

// A response as a browser sees it: status, the headers asked for and the body.
struct Fetched {
    unsigned status = 0;
    std::map<std::string, std::string> headers;
    std::string body;
};

Fetched fetch(unsigned short port, const std::string& target, const std::map<std::string, std::string>& headers = {}) {
    asio::io_context client_io;
    boost::beast::tcp_stream stream(client_io);
    stream.connect({asio::ip::make_address("127.0.0.1"), port});
    http::request<http::string_body> request(http::verb::get, target, 11);
    request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
    for (const auto& [name, value] : headers) request.set(name, value);
    http::write(stream, request);
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> response;
    http::read(stream, buffer, response);
    Fetched out{response.result_int(), {}, response.body()};
    for (const auto& field : response) out.headers[std::string(field.name_string())] = std::string(field.value());
    return out;
}

class TemporaryFolder {
public:
    TemporaryFolder() :
        path_(std::filesystem::temp_directory_path() /
              ("grasp-web-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++))) {
        std::filesystem::create_directories(path_);
    }
    ~TemporaryFolder() { std::filesystem::remove_all(path_); }
    const std::filesystem::path& path() const { return path_; }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path_ / name) << text; }

private:
    static inline int counter_ = 0;
    std::filesystem::path path_;
};

TEST_F(Api, TheGuiIsServedWithoutTheTokenUnderAPolicyThatAllowsNoInlineScript) {
    TemporaryFolder folder;
    folder.write("index.html", "<!doctype html><script type=module src=app.js></script>");
    folder.write("app.js", "console.log('gui')");
    std::filesystem::create_directories(folder.path() / "sub");
    std::ofstream(folder.path() / "sub" / "secret.js") << "not served";
    const auto web = grasp::web::WebAssets::load(folder.path());
    start("s3cret", &web);
    Fetched root = fetch(port(), "/");
    EXPECT_EQ(root.status, 303u);
    EXPECT_EQ(root.headers["Location"], "/gui/");
    Fetched index = fetch(port(), "/gui/");
    ASSERT_EQ(index.status, 200u);
    EXPECT_EQ(index.body.rfind("<!doctype html>", 0), 0u);
    EXPECT_EQ(index.headers["Content-Type"], "text/html; charset=utf-8");
    const std::string policy = index.headers["Content-Security-Policy"];
    EXPECT_NE(policy.find("script-src 'self'"), std::string::npos) << policy;
    EXPECT_EQ(policy.find("unsafe"), std::string::npos) << "no unsafe-inline, no unsafe-eval: " << policy;
    EXPECT_EQ(index.headers["X-Content-Type-Options"], "nosniff");
    Fetched script = fetch(port(), "/gui/app.js");
    EXPECT_EQ(script.status, 200u);
    EXPECT_EQ(script.headers["Content-Type"], "text/javascript; charset=utf-8");
    for (const char* outside : {"/gui/sub/secret.js", "/gui/../CMakeLists.txt", "/gui/%2e%2e/app.js", "/gui/nope.js"}) {
        EXPECT_EQ(fetch(port(), outside).status, 404u) << outside;
    }
    EXPECT_EQ(fetch(port(), "/status").status, 401u) << "the data still needs the token";
    EXPECT_EQ(handler.calls, 0);
}

TEST_F(Api, AGuiTheBuildSkippedIsA404ThatSaysWhy) {
    TemporaryFolder folder;
    folder.write("SKIPPED", "npm ci failed (is the npm registry reachable?)");
    const auto web = grasp::web::WebAssets::load(folder.path());
    EXPECT_TRUE(web.empty());
    start("", &web);
    Fetched index = fetch(port(), "/gui/");
    EXPECT_EQ(index.status, 404u);
    EXPECT_EQ(json::parse(index.body)["error"],
              "the web GUI was skipped at build time: npm ci failed (is the npm registry reachable?)");
    EXPECT_EQ(fetch(port(), "/status").status, 200u);
}

// A page on any web site the operator visits could otherwise drive the cell through the browser (a simple POST needs
// no CORS preflight), or reach it through a DNS name rebound to 127.0.0.1.
TEST_F(Api, BrowsersRequestsFromOtherOriginsAndForeignHostNamesAreRefused) {
    start();
    const Fetched foreign = fetch(port(), "/status", {{"Origin", "http://evil.example"}});
    EXPECT_EQ(foreign.status, 403u);
    EXPECT_EQ(json::parse(foreign.body)["field"], "Origin");
    const Fetched rebound = fetch(port(), "/status", {{"Host", "evil.example:" + std::to_string(port())}});
    EXPECT_EQ(rebound.status, 403u);
    EXPECT_EQ(json::parse(rebound.body)["field"], "Host");
    const std::string self = "http://127.0.0.1:" + std::to_string(port());
    EXPECT_EQ(fetch(port(), "/status", {{"Origin", self}}).status, 200u);
    EXPECT_EQ(fetch(port(), "/status", {{"Host", "localhost:" + std::to_string(port())}}).status, 200u);
    EXPECT_EQ(fetch(port(), "/status", {{"Host", "[::1]:" + std::to_string(port())}}).status, 200u);
    EXPECT_EQ(handler.calls, 3);
}

TEST_F(Api, ABrowsersEventStreamCarriesTheTokenAsASubprotocol) {
    start("s3 cret");
    const auto handshake = [this](const std::string& protocol) {
        asio::io_context client_io;
        websocket::stream<boost::beast::tcp_stream> ws(client_io);
        boost::beast::get_lowest_layer(ws).connect({asio::ip::make_address("127.0.0.1"), port()});
        ws.set_option(websocket::stream_base::decorator([protocol](websocket::request_type& request) {
            if (!protocol.empty()) request.set(http::field::sec_websocket_protocol, protocol);
        }));
        websocket::response_type response;
        boost::beast::error_code error;
        ws.handshake(response, "127.0.0.1", "/events/stream", error);
        return std::make_pair(error, std::string(response[http::field::sec_websocket_protocol]));
    };
    const auto [accepted, chosen] = handshake("other, grasp-token.73332063726574");  // hex of "s3 cret"
    EXPECT_FALSE(accepted) << accepted.message();
    EXPECT_EQ(chosen, "grasp-token.73332063726574");
    EXPECT_EQ(handshake("").first, websocket::error::upgrade_declined);
    EXPECT_EQ(handshake("grasp-token.00").first, websocket::error::upgrade_declined);
}

}  // namespace
