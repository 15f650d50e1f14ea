#include <grasp/util/process.hpp>

#include <gtest/gtest.h>

#include <csignal>

namespace {

using grasp::run_process;
using namespace std::chrono_literals;

TEST(Process, CapturesBothStreamsAndTheExitCode) {
    const auto result = run_process({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"});
    EXPECT_EQ(result.standard_output, "out\n");
    EXPECT_EQ(result.standard_error, "err\n");
    EXPECT_EQ(result.exit_code, 3);
    EXPECT_FALSE(result.succeeded());
    EXPECT_EQ(result.describe_end(), "exited with code 3");
}

TEST(Process, ReportsTheSignalThatEndedIt) {
    const auto result = run_process({"/bin/sh", "-c", "kill -SEGV $$"});
    EXPECT_EQ(result.signal, SIGSEGV);
    EXPECT_NE(result.describe_end().find("signal 11"), std::string::npos);
}

TEST(Process, ATimeoutKillsTheWholeProcessGroup) {
    // The grandchild keeps the pipes open: only killing the group ends the wait.
    const auto result = run_process({"/bin/sh", "-c", "sleep 30 & sleep 30"}, {0.3s, {}});
    EXPECT_TRUE(result.timed_out);
    EXPECT_LT(result.elapsed, 5s);
    EXPECT_NE(result.describe_end().find("timed out"), std::string::npos);
}

TEST(Process, ATimeoutHoldsEvenWhenTheChildClosesItsOutput) {
    const auto result = run_process({"/bin/sh", "-c", "exec >/dev/null 2>&1; sleep 30"}, {0.3s, {}});
    EXPECT_TRUE(result.timed_out);
    EXPECT_LT(result.elapsed, 5s);
}

TEST(Process, PassesEnvironmentAndReportsAMissingProgram) {
    const auto result = run_process({"/bin/sh", "-c", "echo $GRASP_TEST_VALUE"}, {std::nullopt, {{"GRASP_TEST_VALUE", "42"}}});
    EXPECT_EQ(result.standard_output, "42\n");
    const auto missing = run_process({"/nonexistent/program"});
    EXPECT_EQ(missing.exit_code, 127);
    EXPECT_NE(missing.standard_error.find("/nonexistent/program"), std::string::npos);
}

}  // namespace
