// An API's endpoints written as data (method and pattern), in the form docs/api.md lists them. A pattern's last
// segment may be a placeholder in capitals: NAME and ROLE match one segment, PATH the rest of the path (one or more
// segments).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace grasp::web {

// What the placeholder matched ("" for a pattern without one), or nothing when `path` does not match `pattern`.
std::optional<std::string> match_route(std::string_view pattern, std::string_view path);

}  // namespace grasp::web
