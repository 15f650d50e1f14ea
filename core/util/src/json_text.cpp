#include <grasp/util/json_text.hpp>

namespace grasp {

int json_nesting(std::string_view text, int stop_after) {
    int depth = 0, deepest = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > deepest && (deepest = depth) > stop_after) return deepest;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

std::optional<nlohmann::json> parse_json(std::string_view text, std::string* error, int max_depth) {
    if (json_nesting(text, max_depth) > max_depth) {
        if (error) *error = "nested deeper than " + std::to_string(max_depth) + " levels";
        return std::nullopt;
    }
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded()) {
        if (error) *error = "not valid JSON";
        return std::nullopt;
    }
    return value;
}

}  // namespace grasp
