// graspd's control and selection API: HTTP/1.1 with JSON bodies and a WebSocket event stream (Boost.Beast) on the
// daemon's event loop (docs/api.md). This layer parses, authenticates and answers; what a request means is the
// handler's business.
#pragma once

#include <boost/asio/io_context.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace grasp::web {

struct ApiResponse {
    unsigned status = 200;
    nlohmann::json body = nlohmann::json::object();
    // A file rather than JSON (a model for the GUI): sent as is when the content type is set. Shared, so that the
    // answers in flight of one file all point at one copy (web/shared_files.hpp).
    std::shared_ptr<const std::string> raw_body = {};
    std::string content_type = {};
};

// A JSON error naming the field: {"error": message, "field": field}.
ApiResponse api_error(unsigned status, const std::string& message, const std::string& field = "");

// A path segment with its %XX escapes decoded (the GUI encodes a dataset's name: "my%20grasps", "b%C3%BCgel"), or
// nothing for a malformed escape or a NUL, which no name holds.
std::optional<std::string> percent_decoded(std::string_view segment);

using Responder = std::function<void(ApiResponse)>;

class ApiHandler {
public:
    virtual ~ApiHandler() = default;
    // Called on the event loop; `respond` must be called exactly once, on the event loop, now or later.
    virtual void handle(const std::string& method, const std::string& path, const nlohmann::json& body,
                        Responder respond) = 0;
};

// An event-stream subscriber that has sent nothing for half this long is pinged; one that answers nothing for this
// long is closed (docs/api.md, "Events").
inline constexpr std::chrono::seconds event_stream_idle_timeout{6};

class EventHub;
class WebAssets;

class HttpApi {
public:
    // Listens at once (port 0 picks a free one); throws std::system_error when it cannot. A WebSocket upgrade of
    // GET /events/stream subscribes to `events`: the backlog first, then each event as it happens. `web` (may be
    // null) is served under /gui/ without the token: it is the GUI's code, and every datum it shows comes through
    // the API with the token. Browsers' requests from another origin are refused, and without a token so are host
    // names other than loopback ones (DNS rebinding), so that no web page the operator visits can drive the cell.
    HttpApi(boost::asio::io_context& io, const std::string& address, unsigned short port, std::string token,
            ApiHandler& handler, EventHub& events, const WebAssets* web = nullptr);
    ~HttpApi();
    unsigned short port() const;
    void close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace grasp::web
