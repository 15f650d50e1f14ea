// A minimal blocking client of graspd's API, for the demo's robot side and the tests: one request per connection.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace grasp::web {

struct HttpReply {
    unsigned status = 0;
    nlohmann::json body;  // discarded (is_discarded()) when the answer was not JSON
};

// Throws std::system_error when it cannot connect.
HttpReply http_call(unsigned short port, const std::string& method, const std::string& target,
                    const std::string& body = "", const std::string& token = "", const std::string& host = "127.0.0.1");

}  // namespace grasp::web
