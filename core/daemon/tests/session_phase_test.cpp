#include <grasp/daemon/session_phase.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

using grasp::daemon::SessionPhase;

// The row of docs/api.md that documents GET /status.
std::string status_row_of_the_api_reference() {
    std::ifstream file(grasp::harness::source_dir() / "docs" / "api.md");
    for (std::string line; std::getline(file, line);) {
        if (line.rfind("| `GET /status`", 0) == 0) return line;
    }
    return "";
}

TEST(SessionPhase, EveryPhaseHasTheNameTheApiReferenceDocuments) {
    const std::string row = status_row_of_the_api_reference();
    ASSERT_FALSE(row.empty()) << "docs/api.md has no GET /status row";
    for (const SessionPhase phase : {SessionPhase::waiting_for_localisers, SessionPhase::teaching,
                                     SessionPhase::stopped, SessionPhase::stopping}) {
        const std::string name(to_string(phase));
        EXPECT_NE(row.find("`" + name + "`"), std::string::npos) << name << " is not in: " << row;
    }
}

TEST(SessionPhase, NamesAreDistinct) {
    EXPECT_NE(to_string(SessionPhase::stopped), to_string(SessionPhase::stopping));
    EXPECT_EQ(to_string(SessionPhase::waiting_for_localisers), "waiting_for_localisers");
}

}  // namespace
