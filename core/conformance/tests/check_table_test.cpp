#include <grasp/conformance/checks.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace {

using grasp::conformance::all_checks;
using grasp::conformance::CheckSpec;

// docs/conformance.md's table: each check's row, by name.
std::map<std::string, std::string> documented_checks() {
    std::ifstream file(grasp::harness::source_dir() / "docs" / "conformance.md");
    std::map<std::string, std::string> rows;
    for (std::string line; std::getline(file, line);) {
        if (line.rfind("| `", 0) != 0) continue;
        const auto end = line.find('`', 3);
        if (end != std::string::npos) rows[line.substr(3, end - 3)] = line;
    }
    return rows;
}

TEST(CheckTable, EveryCheckHasAFunctionAndDependsOnlyOnChecksBeforeIt) {
    std::set<std::string> earlier;
    for (const CheckSpec& check : all_checks()) {
        EXPECT_NE(check.function, nullptr) << check.name;
        EXPECT_FALSE(check.summary.empty()) << check.name;
        for (const std::string& dependency : check.depends_on) {
            EXPECT_TRUE(earlier.count(dependency))
                << check.name << " depends on " << dependency << ", which does not run before it";
        }
        EXPECT_TRUE(earlier.insert(check.name).second) << check.name << " is listed twice";
    }
}

TEST(CheckTable, TheReferenceDocumentsEveryCheckAndNoOther) {
    const auto documented = documented_checks();
    std::set<std::string> names;
    for (const CheckSpec& check : all_checks()) {
        names.insert(check.name);
        EXPECT_TRUE(documented.count(check.name)) << check.name << " is missing from docs/conformance.md";
    }
    for (const auto& [name, row] : documented) {
        EXPECT_TRUE(names.count(name)) << "docs/conformance.md documents " << name << ", which the suite lacks";
    }
}

TEST(CheckTable, AnUnknownCheckFailsByName) {
    const auto result = grasp::conformance::run_check("no.such_check", "/nonexistent.so");
    EXPECT_EQ(result.outcome, grasp::conformance::Outcome::fail);
    EXPECT_EQ(result.detail, "no such check");
}

}  // namespace
