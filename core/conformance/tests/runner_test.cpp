#include <grasp/conformance/runner.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

// dlopen searches the system's library path for a name without a slash: a plugin named by its bare file name in
// the current folder did not load, and `grasp conformance libm.so.6` tested the system's libm.
TEST(Runner, ABareFileNameIsTheFileInTheCurrentFolder) {
    const fs::path before = fs::current_path();
    fs::current_path(grasp::harness::builtin_plugin("grasp_scoring_euclidean").parent_path());
    grasp::conformance::RunOptions options;
    options.in_process = true;
    const auto local = grasp::conformance::run_suite("grasp_scoring_euclidean.so", options);
    const grasp::harness::TemporaryFolder empty;
    fs::current_path(empty.path());
    const auto system = grasp::conformance::run_suite("libm.so.6", options);
    fs::current_path(before);
    ASSERT_FALSE(local.checks.empty());
    EXPECT_EQ(local.checks.front().name, "library.loads");
    EXPECT_EQ(grasp::conformance::outcome_name(local.checks.front().outcome), std::string("pass"))
        << local.checks.front().detail;
    EXPECT_EQ(local.path, "grasp_scoring_euclidean.so") << "the report names the file as the user did";
    EXPECT_EQ(grasp::conformance::outcome_name(system.checks.front().outcome), std::string("fail"))
        << "there is no libm.so.6 in an empty folder";
}

}  // namespace
