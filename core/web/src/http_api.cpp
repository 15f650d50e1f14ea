#include <grasp/web/event_hub.hpp>
#include <grasp/web/http_api.hpp>
#include <grasp/web/web_assets.hpp>
#include <grasp/util/json_text.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/http/span_body.hpp>
#include <boost/beast/websocket.hpp>

#include <deque>
#include <map>

#include <spdlog/spdlog.h>

namespace grasp::web {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using asio::ip::tcp;

ApiResponse api_error(unsigned status, const std::string& message, const std::string& field) {
    ApiResponse r{status, {{"error", message}}};
    if (!field.empty()) r.body["field"] = field;
    return r;
}

std::optional<std::string> percent_decoded(std::string_view segment) {
    const auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    out.reserve(segment.size());
    for (std::size_t i = 0; i < segment.size(); ++i) {
        if (segment[i] != '%') {
            out += segment[i];
            continue;
        }
        if (i + 2 >= segment.size()) return std::nullopt;
        const int high = hex(segment[i + 1]), low = hex(segment[i + 2]);
        if (high < 0 || low < 0) return std::nullopt;
        out += static_cast<char>(high * 16 + low);
        i += 2;
    }
    if (out.find('\0') != std::string::npos) return std::nullopt;
    return out;
}

namespace {

constexpr std::size_t max_body_bytes = 1 << 20;
// A subscriber this far behind is not reading: it is dropped rather than let the daemon's memory grow.
constexpr std::size_t max_queued_events = 2000;
// Connections open at once from one address, event streams among them. Each has at most one answer in flight, so
// this bounds what one client can make graspd hold; the GUI's windows and a robot need a handful.
constexpr std::size_t max_connections_per_client = 64;

// What a connection holds while it is open, the count of its address's connections going down when the last holder
// (the HTTP connection or the event stream it became) lets go.
using ConnectionTicket = std::shared_ptr<void>;

// The GUI's pages run only scripts and styles of their own origin: no inline script, no eval, nothing from a CDN.
constexpr const char* content_security_policy =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; "
    "base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

// Browsers cannot put a header on a WebSocket, so the GUI offers the token as a subprotocol, hex-encoded to stay a
// valid HTTP token: "grasp-token.<hex>".
std::string token_subprotocol(const std::string& token) {
    static const char* digits = "0123456789abcdef";
    std::string protocol = "grasp-token.";
    for (const unsigned char c : token) {
        protocol += digits[c >> 4];
        protocol += digits[c & 15];
    }
    return protocol;
}

bool offers_subprotocol(const http::request<http::string_body>& request, const std::string& wanted) {
    const auto field = request.find(http::field::sec_websocket_protocol);
    if (field == request.end()) return false;
    std::string_view offered(field->value().data(), field->value().size());
    while (!offered.empty()) {
        const auto comma = offered.find(',');
        std::string_view one = offered.substr(0, comma);
        while (!one.empty() && one.front() == ' ') one.remove_prefix(1);
        while (!one.empty() && one.back() == ' ') one.remove_suffix(1);
        if (one == wanted) return true;
        if (comma == std::string_view::npos) break;
        offered.remove_prefix(comma + 1);
    }
    return false;
}

// A Host header naming this machine by a loopback address or "localhost", with or without a port.
bool is_loopback_host(std::string_view host) {
    if (!host.empty() && host.front() == '[') {
        const auto end = host.find(']');
        if (end == std::string_view::npos) return false;
        host = host.substr(1, end - 1);
    } else if (const auto colon = host.rfind(':'); colon != std::string_view::npos) {
        host = host.substr(0, colon);
    }
    if (host == "localhost") return true;
    boost::system::error_code error;
    const auto address = asio::ip::make_address(std::string(host), error);
    return !error && address.is_loopback();
}

// One WebSocket subscriber: the backlog, then every event, one text frame of JSON each, written in order.
class EventStream : public std::enable_shared_from_this<EventStream> {
public:
    EventStream(beast::tcp_stream stream, EventHub& hub, ConnectionTicket ticket) :
        socket_(std::move(stream)), hub_(hub), ticket_(std::move(ticket)) {}

    // `subprotocol`: the one the client offered and the server takes (a browser drops a stream that gets none).
    void start(http::request<http::string_body> request, std::string subprotocol) {
        beast::get_lowest_layer(socket_).expires_never();  // the WebSocket's own timeouts take over
        // A subscriber may send nothing for hours: the server pings it when idle (every half timeout) and closes a
        // stream that answers nothing, rather than closing a silent but live one after Beast's default 300 s.
        websocket::stream_base::timeout timeouts = websocket::stream_base::timeout::suggested(beast::role_type::server);
        timeouts.idle_timeout = event_stream_idle_timeout;
        timeouts.keep_alive_pings = true;
        socket_.set_option(timeouts);
        socket_.set_option(websocket::stream_base::decorator([subprotocol](websocket::response_type& response) {
            response.set(http::field::server, "graspd");
            if (!subprotocol.empty()) response.set(http::field::sec_websocket_protocol, subprotocol);
        }));
        socket_.async_accept(request, [self = shared_from_this()](beast::error_code error) {
            if (error) return;
            for (const nlohmann::json& event : self->hub_.backlog()) self->queue_.push_back(json_text(event));
            std::weak_ptr<EventStream> weak = self;
            self->subscription_ = self->hub_.subscribe([weak](const nlohmann::json& event) {
                if (auto stream = weak.lock()) stream->send(json_text(event));
            });
            self->write_next();
            self->read();
        });
    }

private:
    // Clients send nothing but close frames and pings; reading is how a closed stream is noticed.
    void read() {
        socket_.async_read(incoming_, [self = shared_from_this()](beast::error_code error, std::size_t) {
            if (error) return self->end();
            self->incoming_.consume(self->incoming_.size());
            self->read();
        });
    }

    void send(std::string text) {
        if (ended_) return;
        if (queue_.size() >= max_queued_events) {
            end();
            beast::get_lowest_layer(socket_).close();  // a close frame would queue behind the backlog
            return;
        }
        queue_.push_back(std::move(text));
        if (queue_.size() == 1 && !writing_) write_next();
    }

    void write_next() {
        if (ended_ || queue_.empty()) return;
        writing_ = true;
        socket_.text(true);
        socket_.async_write(asio::buffer(queue_.front()),
                            [self = shared_from_this()](beast::error_code error, std::size_t) {
                                self->writing_ = false;
                                if (error) return self->end();
                                self->queue_.pop_front();
                                self->write_next();
                            });
    }

    void end() {
        if (ended_) return;
        ended_ = true;
        if (subscription_ != 0) hub_.unsubscribe(subscription_);
    }

    websocket::stream<beast::tcp_stream> socket_;
    EventHub& hub_;
    ConnectionTicket ticket_;
    beast::flat_buffer incoming_;
    std::deque<std::string> queue_;
    std::size_t subscription_ = 0;
    bool writing_ = false;
    bool ended_ = false;
};

// A parse error of Beast's, as opposed to the client closing (before or within a request) or a timeout.
bool is_malformed(const beast::error_code& error) {
    return error.category() == beast::error_code(http::error::bad_method).category() &&
           error != http::error::end_of_stream && error != http::error::partial_message &&
           error != http::error::need_more && error != http::error::need_buffer;
}

class Connection : public std::enable_shared_from_this<Connection> {
public:
    Connection(tcp::socket socket, const std::string& token, ApiHandler& handler, EventHub& events,
               const WebAssets* web, ConnectionTicket ticket) :
        stream_(std::move(socket)),
        token_(token),
        handler_(handler),
        events_(events),
        web_(web),
        ticket_(std::move(ticket)) {}

    void start() { read(); }

    // Answered at once, before its request is read, and closed.
    void refuse_busy() {
        reply(api_error(503, "this client has " + std::to_string(max_connections_per_client) +
                                 " connections open to graspd already; close one or reuse it (keep-alive)"),
              false);
    }

private:
    void read() {
        parser_.emplace();
        parser_->body_limit(max_body_bytes);
        stream_.expires_after(std::chrono::seconds(30));  // an idle or slow client does not hold a connection
        http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code error, std::size_t) {
            if (error == http::error::body_limit) {
                return self->reply(api_error(413, "the request body is larger than 1 MiB"), false);
            }
            if (error == http::error::header_limit) {
                return self->reply(api_error(431, "the request's header is larger than 8 KiB"), false);
            }
            if (is_malformed(error)) {
                return self->reply(api_error(400, "malformed HTTP request: " + error.message()), false);
            }
            if (error) return;  // closed or timed out: nobody to answer
            self->dispatch(self->parser_->release());
        });
    }

    // A browser names the page's origin; only pages this server gave may call it.
    std::optional<ApiResponse> refuse_foreign(const http::request<http::string_body>& request) const {
        // Proxies and servers disagree on which of two Host headers counts (RFC 9112 §3.2 makes it a 400).
        if (request.count(http::field::host) > 1) return api_error(400, "a request carries one Host header", "Host");
        const auto host = request.find(http::field::host);
        const std::string_view host_name =
            host == request.end() ? std::string_view() : std::string_view(host->value().data(), host->value().size());
        if (token_.empty() && !is_loopback_host(host_name)) {
            return api_error(403,
                             "without api/token this API answers only requests to a loopback address or "
                             "localhost, not to '" +
                                 std::string(host_name) + "'",
                             "Host");
        }
        const auto origin = request.find(http::field::origin);
        if (origin != request.end() && origin->value() != "http://" + std::string(host_name)) {
            return api_error(
                403,
                "a page from " + std::string(origin->value()) + " may not call this API: only the GUI it serves may",
                "Origin");
        }
        return std::nullopt;
    }

    void dispatch(http::request<http::string_body> request) {
        const bool keep_alive = request.keep_alive();
        if (auto refusal = refuse_foreign(request)) return reply(std::move(*refusal), keep_alive);
        std::string path(request.target());
        if (const auto query = path.find('?'); query != std::string::npos) path.erase(query);
        const bool reads = request.method() == http::verb::get || request.method() == http::verb::head;
        if (reads && !websocket::is_upgrade(request) && (path == "/" || path.rfind("/gui/", 0) == 0)) {
            return serve_gui(path, request.method() == http::verb::head, keep_alive);
        }
        const bool upgrade = websocket::is_upgrade(request);
        std::string subprotocol;
        if (!token_.empty()) {
            const auto auth = request.find(http::field::authorization);
            if (upgrade && offers_subprotocol(request, token_subprotocol(token_))) {
                subprotocol = token_subprotocol(token_);
            } else if (auth == request.end() || auth->value() != "Bearer " + token_) {
                return reply(api_error(401, "this API needs 'Authorization: Bearer <token>' (api/token)"), keep_alive);
            }
        }
        if (upgrade) {
            if (path != "/events/stream") {
                return reply(api_error(404, "only /events/stream is a WebSocket", "path"), false);
            }
            return std::make_shared<EventStream>(std::move(stream_), events_, std::move(ticket_))
                ->start(std::move(request), std::move(subprotocol));
        }
        nlohmann::json body = nlohmann::json::object();
        if (!request.body().empty()) {
            std::string why;
            std::optional<nlohmann::json> parsed = parse_json(request.body(), &why);
            if (!parsed) return reply(api_error(400, "the body is " + why), keep_alive);
            body = std::move(*parsed);
            if (!body.is_object()) return reply(api_error(400, "the body must be a JSON object"), keep_alive);
        }
        auto self = shared_from_this();
        try {
            handler_.handle(std::string(request.method_string()), path, body,
                            [self, keep_alive](ApiResponse response) { self->reply(std::move(response), keep_alive); });
        } catch (const std::exception& e) {  // the daemon never crashes on input
            reply(api_error(500, std::string("internal error: ") + e.what()), keep_alive);
        }
    }

    void serve_gui(const std::string& path, bool head_only, bool keep_alive) {
        if (path == "/") {
            ApiResponse moved{303, {}, {}, "text/plain; charset=utf-8"};
            return reply(std::move(moved), keep_alive, "/gui/");
        }
        if (!web_ || web_->empty()) {
            return reply(api_error(404, web_ ? web_->missing_reason() : "this server has no web GUI", "path"),
                         keep_alive);
        }
        const WebAsset* asset = web_->find(path.substr(5));
        if (!asset) return reply(api_error(404, "the web GUI has no " + path, "path"), keep_alive);
        reply({200, {}, head_only ? nullptr : asset->body, asset->content_type}, keep_alive);
    }

    void reply(ApiResponse response, bool keep_alive, const std::string& location = "") {
        // The body is written from where it lies (a shared file, a served asset): the message only points at it,
        // and the completion handler keeps it alive until the write is done.
        using Message = http::response<http::span_body<const char>>;
        auto message = std::make_shared<Message>(static_cast<http::status>(response.status), 11);
        message->set(http::field::server, "graspd");
        message->set("X-Content-Type-Options", "nosniff");
        message->set(http::field::cache_control, "no-store");
        if (!location.empty()) message->set(http::field::location, location);
        message->keep_alive(keep_alive);
        std::shared_ptr<const std::string> body = std::move(response.raw_body);
        if (response.content_type.empty()) {
            message->set(http::field::content_type, "application/json");
            body = std::make_shared<const std::string>(json_text(response.body, 2) + "\n");
        } else {
            message->set(http::field::content_type, response.content_type);
            message->set("Content-Security-Policy", content_security_policy);
            message->set("Referrer-Policy", "no-referrer");
        }
        if (body) message->body() = {body->data(), body->size()};
        message->prepare_payload();
        http::async_write(stream_, *message,
                          [self = shared_from_this(), message, body](beast::error_code error, std::size_t) {
                              if (error || !message->keep_alive()) {
                                  beast::error_code ignored;
                                  self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                                  return;
                              }
                              self->read();
                          });
    }

    beast::tcp_stream stream_;
    beast::flat_buffer buffer_;
    std::optional<http::request_parser<http::string_body>> parser_;
    std::string token_;
    ApiHandler& handler_;
    EventHub& events_;
    const WebAssets* web_;
    ConnectionTicket ticket_;
};

}  // namespace

struct HttpApi::Impl {
    Impl(asio::io_context& io, const std::string& address, unsigned short port, std::string t, ApiHandler& h,
         EventHub& e, const WebAssets* w) :
        acceptor(io), token(std::move(t)), handler(h), events(e), web(w) {
        const tcp::endpoint endpoint(asio::ip::make_address(address), port);
        try {
            acceptor.open(endpoint.protocol());
            acceptor.set_option(tcp::acceptor::reuse_address(true));
            acceptor.bind(endpoint);
            acceptor.listen();
        } catch (const boost::system::system_error& e) {  // "bind: Address already in use" said no port
            throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " +
                                     e.code().message());
        }
        accept();
    }
    void accept() {
        acceptor.async_accept([this](beast::error_code error, tcp::socket socket) {
            if (error == asio::error::operation_aborted || !acceptor.is_open()) return;  // closed
            if (error) {
                // Out of descriptors (EMFILE, ENFILE) or memory: the connection waits in the backlog; try again soon
                // rather than stop serving. Logging waits until accepting works again: a log sink (or a sanitizer's
                // report) may itself need a descriptor.
                if (failed_accepts++ == 0) first_accept_error = error;
                retry.expires_after(std::chrono::milliseconds(100));
                retry.async_wait([this](beast::error_code timer_error) {
                    if (!timer_error) accept();
                });
                return;
            }
            if (failed_accepts > 0) {
                spdlog::warn("graspd API: {} accepts failed ({}) before this one; connections waited meanwhile",
                             failed_accepts, first_accept_error.message());
                failed_accepts = 0;
            }
            beast::error_code no_peer;
            const asio::ip::address client = socket.remote_endpoint(no_peer).address();
            std::size_t& open = (*open_per_client)[client];
            if (open >= max_connections_per_client) {
                std::make_shared<Connection>(std::move(socket), token, handler, events, web, nullptr)->refuse_busy();
                return accept();
            }
            ++open;
            // The count outlives this object when a connection does (the loop may still run their handlers).
            ConnectionTicket ticket(nullptr, [counts = open_per_client, client](void*) {
                if (--(*counts)[client] == 0) counts->erase(client);
            });
            std::make_shared<Connection>(std::move(socket), token, handler, events, web, std::move(ticket))->start();
            accept();
        });
    }
    tcp::acceptor acceptor;
    asio::steady_timer retry{acceptor.get_executor()};
    std::size_t failed_accepts = 0;
    beast::error_code first_accept_error;
    std::shared_ptr<std::map<asio::ip::address, std::size_t>> open_per_client =
        std::make_shared<std::map<asio::ip::address, std::size_t>>();
    std::string token;
    ApiHandler& handler;
    EventHub& events;
    const WebAssets* web;
};

HttpApi::HttpApi(asio::io_context& io, const std::string& address, unsigned short port, std::string token,
                 ApiHandler& handler, EventHub& events, const WebAssets* web) :
    impl_(std::make_unique<Impl>(io, address, port, std::move(token), handler, events, web)) {}

HttpApi::~HttpApi() = default;

unsigned short HttpApi::port() const { return impl_->acceptor.local_endpoint().port(); }

void HttpApi::close() {
    beast::error_code ignored;
    impl_->retry.cancel();
    impl_->acceptor.close(ignored);
}

}  // namespace grasp::web
