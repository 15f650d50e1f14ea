#include <grasp/util/child_process.hpp>
#include <grasp/util/process.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <thread>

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
    const auto result =
        run_process({"/bin/sh", "-c", "echo $GRASP_TEST_VALUE"}, {std::nullopt, {{"GRASP_TEST_VALUE", "42"}}});
    EXPECT_EQ(result.standard_output, "42\n");
    const auto missing = run_process({"/nonexistent/program"});
    EXPECT_EQ(missing.exit_code, 127);
    EXPECT_NE(missing.standard_error.find("/nonexistent/program"), std::string::npos);
}

}  // namespace

namespace {

using grasp::ChildProcess;
using namespace std::chrono_literals;

bool alive(int pid) { return ::kill(pid, 0) == 0; }

TEST(ChildProcess, ReadsLinesWithATimeoutAndFindsAPrefixedOne) {
    ChildProcess child({"/bin/sh", "-c", "echo chatter; echo LISTENING 4242; sleep 30"});
    EXPECT_EQ(child.wait_for_line("LISTENING ", 5s), "4242");
    EXPECT_FALSE(child.read_line(100ms)) << "nothing more within the timeout";
    EXPECT_TRUE(child.running());
}

TEST(ChildProcess, StoppingEndsTheWholeGroupEvenAfterTheChildExited) {
    ChildProcess child({"sleep 30 & echo $!; exit 0"}, {.capture_output = true, .through_shell = true});
    const auto grandchild = child.read_line(5s);
    ASSERT_TRUE(grandchild);
    const int pid = std::stoi(*grandchild);
    for (int i = 0; i < 200 && child.running(); ++i) std::this_thread::sleep_for(10ms);
    EXPECT_FALSE(child.running());
    EXPECT_EQ(child.exit_status(), 0);
    EXPECT_TRUE(alive(pid)) << "the grandchild outlived its parent, as daemons do";
    child.stop();
    for (int i = 0; i < 200 && alive(pid); ++i) std::this_thread::sleep_for(10ms);
    EXPECT_FALSE(alive(pid)) << "stop() ends the group";
}

TEST(ChildProcess, AGracefulStopIsSigtermThenSigkill) {
    ChildProcess polite({"/bin/sh", "-c", "sleep 30"});
    polite.stop(2s);
    EXPECT_EQ(polite.exit_status(), -SIGTERM);
    ChildProcess stubborn({"trap '' TERM; echo ready; while :; do sleep 0.05; done"},
                          {.capture_output = true, .through_shell = true});
    ASSERT_TRUE(stubborn.read_line(5s));
    const auto start = std::chrono::steady_clock::now();
    stubborn.stop(300ms);
    EXPECT_EQ(stubborn.exit_status(), -SIGKILL);
    EXPECT_LT(std::chrono::steady_clock::now() - start, 3s);
}

}  // namespace
