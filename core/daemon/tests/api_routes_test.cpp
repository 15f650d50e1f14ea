// graspd routes by one table (Daemon::endpoints()); docs/api.md is held equal to it here, so that an endpoint is
// neither answered undocumented nor documented unanswered.
#include <grasp/daemon/daemon.hpp>

#include <grasp/config/yaml_file.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

namespace {

// "METHOD /path" for every `METHOD /path` in the text, and for each `/path` that follows one in the same table cell
// (`GET /scene/object_model`, `/scene/robot`).
std::set<std::string> documented_endpoints(const std::string& text) {
    std::set<std::string> found;
    const std::regex endpoint("`(GET|POST|PUT|DELETE|PATCH) (/[^` ]*)`");
    const std::regex more("^, `(/[^` ]*)`");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), endpoint); it != std::sregex_iterator(); ++it) {
        const std::string method = (*it)[1].str();
        found.insert(method + " " + (*it)[2].str());
        auto at = text.begin() + (*it).position(0) + (*it).length(0);
        for (std::smatch next; std::regex_search(at, text.end(), next, more); at = next[0].second) {
            found.insert(method + " " + next[1].str());
        }
    }
    return found;
}

TEST(ApiRoutes, DocsApiListsEveryEndpointGraspdAnswersAndNoOther) {
    std::set<std::string> documented =
        documented_endpoints(grasp::config::read_text_file(grasp::harness::source_dir() / "docs" / "api.md"));
    // The HTTP layer's own: the WebSocket upgrade, and the redirect to the GUI's files.
    ASSERT_EQ(documented.erase("GET /events/stream"), 1u);
    ASSERT_EQ(documented.erase("GET /"), 1u);
    const std::vector<std::string> routed = grasp::daemon::Daemon::endpoints();
    EXPECT_EQ(documented, std::set<std::string>(routed.begin(), routed.end()));
    EXPECT_EQ(std::set<std::string>(routed.begin(), routed.end()).size(), routed.size()) << "each route once";
}

}  // namespace
