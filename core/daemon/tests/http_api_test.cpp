// The API layer over a real TCP socket on a loopback port: routing to the handler, refusals it makes itself
// (authentication, bodies that are not JSON objects, oversized bodies, handler exceptions) and the WebSocket stream.
#include <grasp/daemon/event_hub.hpp>
#include <grasp/daemon/http_api.hpp>
#include <grasp/daemon/http_client.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>

#include <filesystem>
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
using grasp::daemon::ApiResponse;
using grasp::daemon::http_call;
using grasp::daemon::Responder;
using nlohmann::json;

// Echoes what it was asked, or fails in the way the path names.
class EchoHandler final : public grasp::daemon::ApiHandler {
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
    void start(const std::string& token = "") {
        api = std::make_unique<grasp::daemon::HttpApi>(io, "127.0.0.1", 0, token, handler, events);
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
    grasp::daemon::EventHub events;
    std::unique_ptr<grasp::daemon::HttpApi> api;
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

}  // namespace
