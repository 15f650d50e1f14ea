#include <grasp/web/routes.hpp>

#include <algorithm>
#include <cctype>

namespace grasp::web {

std::optional<std::string> match_route(std::string_view pattern, std::string_view path) {
    const std::size_t slash = pattern.rfind('/');
    const std::string_view last = pattern.substr(slash + 1);
    const bool placeholder = !last.empty() && std::all_of(last.begin(), last.end(), [](char c) {
        return std::isupper(static_cast<unsigned char>(c));
    });
    if (!placeholder) return path == pattern ? std::optional<std::string>("") : std::nullopt;
    const std::string_view prefix = pattern.substr(0, slash + 1);
    if (path.substr(0, prefix.size()) != prefix || path.size() == prefix.size()) return std::nullopt;
    const std::string_view rest = path.substr(prefix.size());
    if (last != "PATH" && rest.find('/') != std::string_view::npos) return std::nullopt;
    return std::string(rest);
}

}  // namespace grasp::web
