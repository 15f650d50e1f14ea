// JSON as text, both ways. Written for people and clients: strings come from files, plugins and requests and need
// not be valid UTF-8; nlohmann's dump() throws on such a string (a raw type_error where a message was due, or an
// event loop that stops), so invalid bytes are written as U+FFFD instead. Read from outside the process (HTTP
// bodies, evaluation reports, a tracker's lines, a plugin's answers) with its nesting bounded: nlohmann::json parses
// iteratively but copies and compares recursively, and a 234 KB body of 120,000 nested lists parsed fine and then
// took graspd down when a handler copied a member. No input of ours nests deeper than a few levels.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace grasp {

inline std::string json_text(const nlohmann::json& value, int indent = -1) {
    return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

inline constexpr int max_json_depth = 64;

// How deep `text`'s lists and objects nest (strings skipped), counting no further than `stop_after`.
int json_nesting(std::string_view text, int stop_after);

// The value, or nothing with `error` saying why ("not valid JSON", "nested deeper than 64 levels").
std::optional<nlohmann::json> parse_json(std::string_view text, std::string* error = nullptr,
                                         int max_depth = max_json_depth);

}  // namespace grasp
