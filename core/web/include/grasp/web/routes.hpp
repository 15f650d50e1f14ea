// An API's endpoints written as data (method and pattern), in the form docs/api.md lists them. A pattern's last
// segment may be a placeholder in capitals: NAME and ROLE match one segment, PATH the rest of the path (one or more
// segments).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace grasp::web {

// What the placeholder matched ("" for a pattern without one), or nothing when `path` does not match `pattern`.
std::optional<std::string> match_route(std::string_view pattern, std::string_view path);

// One endpoint as docs/api.md lists it.
struct Endpoint {
    const char* method;
    const char* pattern;
};

// Which entry of a route table answers a request.
struct RouteMatch {
    std::optional<std::size_t> index;  // the entry that answers, or none
    std::string placeholder;           // what its pattern's placeholder matched
    std::string allowed;               // when none answers but some take the path: their methods ("GET or PUT")
};

inline const Endpoint& endpoint_of(const Endpoint& endpoint) { return endpoint; }
template <class Route>
const Endpoint& endpoint_of(const Route& route) {
    return route.endpoint;
}

// `table` holds endpoints, or routes with an `endpoint`, in the order they are tried.
template <class Table>
RouteMatch match_endpoint(const Table& table, std::string_view method, std::string_view path) {
    RouteMatch match;
    for (std::size_t i = 0; i < std::size(table); ++i) {
        const Endpoint& endpoint = endpoint_of(table[i]);
        std::optional<std::string> placeholder = match_route(endpoint.pattern, path);
        if (!placeholder) continue;
        if (method == endpoint.method) return {i, std::move(*placeholder), {}};
        match.allowed += (match.allowed.empty() ? "" : " or ") + std::string(endpoint.method);
    }
    return match;
}

}  // namespace grasp::web
