// JSON as text for people and clients. Strings come from files, plugins and requests and need not be valid UTF-8;
// nlohmann's dump() throws on such a string (a raw type_error where a message was due, or an event loop that
// stops), so invalid bytes are written as U+FFFD instead.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace grasp {

inline std::string json_text(const nlohmann::json& value, int indent = -1) {
    return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace grasp
