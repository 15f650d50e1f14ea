#include <grasp/util/json_text.hpp>
#include <grasp/web/http_client.hpp>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

namespace grasp::web {

namespace http = boost::beast::http;

HttpReply http_call(unsigned short port, const std::string& method, const std::string& target, const std::string& body,
                    const std::string& token, const std::string& host) {
    boost::asio::io_context io;
    boost::beast::tcp_stream stream(io);
    stream.connect({boost::asio::ip::make_address(host), port});
    stream.expires_after(std::chrono::seconds(60));
    http::request<http::string_body> request(http::string_to_verb(method), target, 11);
    request.set(http::field::host, host);
    request.set(http::field::content_type, "application/json");
    if (!token.empty()) request.set(http::field::authorization, "Bearer " + token);
    request.body() = body;
    request.prepare_payload();
    http::write(stream, request);
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> response;
    http::read(stream, buffer, response);
    std::optional<nlohmann::json> answer = parse_json(response.body());
    return {response.result_int(), answer ? std::move(*answer) : nlohmann::json(nlohmann::json::value_t::discarded)};
}

}  // namespace grasp::web
