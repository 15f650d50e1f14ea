// The session's event kinds are named once (session_events.hpp); the GUI's table of them and docs/api.md's are held
// equal to that list here, so that a kind added to the session cannot go unknown to the GUI or undocumented.
#include <grasp/daemon/session_events.hpp>

#include <grasp/config/yaml_file.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

namespace {

std::set<std::string> session_kinds() {
    std::set<std::string> names;
    for (const auto& [kind, name] : grasp::daemon::session_event_names) names.insert(name);
    return names;
}

// Every `name` in `text` that `pattern`'s first group captures.
std::set<std::string> captured(const std::string& text, const std::regex& pattern) {
    std::set<std::string> names;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it) {
        names.insert((*it)[1].str());
    }
    return names;
}

TEST(SessionEvents, EveryKindHasItsOwnNameInTheEnumsOrder) {
    const auto& table = grasp::daemon::session_event_names;
    EXPECT_EQ(session_kinds().size(), std::size(table)) << "no name twice";
    for (std::size_t i = 0; i < std::size(table); ++i) {
        EXPECT_EQ(static_cast<std::size_t>(table[i].kind), i) << table[i].name << ": name_of indexes by the enum";
        EXPECT_STREQ(grasp::daemon::name_of(table[i].kind), table[i].name);
    }
}

TEST(SessionEvents, TheGuiKnowsEveryKindAndNoOther) {
    const std::string table =
        grasp::config::read_text_file(grasp::harness::source_dir() / "hosts" / "web-gui" / "src" / "events.js");
    std::set<std::string> gui = captured(table, std::regex(R"(\n  ([a-z_]+): '\1',)"));
    ASSERT_EQ(gui.erase("log"), 1u) << "the hub's own kind: a log line";
    EXPECT_EQ(gui, session_kinds());
}

TEST(SessionEvents, DocsApiListsEveryKindAndNoOther) {
    const std::string api = grasp::config::read_text_file(grasp::harness::source_dir() / "docs" / "api.md");
    const std::size_t start = api.find("Every kind of event");
    ASSERT_NE(start, std::string::npos);
    const std::size_t end = api.find("\n\n", api.find("| `event` |", start));
    const std::string rows = api.substr(start, end - start);
    // The first cell of each row: one kind, or several (`a`, `b`, `c`).
    std::set<std::string> documented;
    for (const std::string& cell : captured(rows, std::regex(R"(\n\| ([^|]+) \|)"))) {
        for (const std::string& name : captured(cell, std::regex("`([a-z_]+)`"))) documented.insert(name);
    }
    ASSERT_EQ(documented.erase("event"), 1u) << "the table's header";
    ASSERT_EQ(documented.erase("log"), 1u);
    EXPECT_EQ(documented, session_kinds());
}

}  // namespace
