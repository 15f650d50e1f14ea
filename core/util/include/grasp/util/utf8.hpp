// UTF-8 validity, as YAML streams and JSON texts must have it: nlohmann's dump() throws on anything else, and
// yaml-cpp's emitter replaces each bad byte with U+FFFD, so text that is not UTF-8 changes each time it is written.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace grasp {

// The offset of the first byte that does not belong to a well-formed UTF-8 sequence (by its lead and continuation
// bytes), or nothing when `text` is UTF-8. ASCII runs are skipped eight bytes at a time.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

inline bool is_utf8(std::string_view text) { return !first_invalid_utf8(text); }

}  // namespace grasp
