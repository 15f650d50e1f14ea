#include <grasp/util/process.hpp>
#include <grasp/util/spawn.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <fcntl.h>
#include <pthread.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

using grasp::run_process;
using grasp::spawn;
using grasp::SpawnError;

int wait_for_exit(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// The line of /proc/self/status that starts with `field`, as the program itself saw it.
std::string status_field(const std::string& status, const std::string& field) {
    std::istringstream lines(status);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(field + ":", 0) == 0) return line.substr(field.size() + 1);
    }
    return "";
}

TEST(Spawn, AProgramThatCannotBeExecutedIsAnErrorNamingIt) {
    try {
        spawn({"/nonexistent/program", "--flag"});
        FAIL() << "spawn returned";
    } catch (const SpawnError& error) {
        EXPECT_EQ(error.code().value(), ENOENT);
        EXPECT_EQ(error.program(), "/nonexistent/program");
        EXPECT_NE(std::string(error.what()).find("cannot execute /nonexistent/program"), std::string::npos);
    }
    EXPECT_THROW(spawn({"/etc/hostname"}), SpawnError) << "not executable";
    EXPECT_THROW(spawn({}), std::invalid_argument);
}

TEST(Spawn, TheChildLeadsAProcessGroupOfItsOwn) {
    int fds[2];
    ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
    const pid_t pid = spawn({"/bin/sh", "-c", "read line"}, {.standard_input = fds[0]});
    EXPECT_EQ(::getpgid(pid), pid);
    ::close(fds[0]);
    ::close(fds[1]);  // end of input: the child's read returns
    EXPECT_EQ(wait_for_exit(pid), 1);
}

TEST(Spawn, TheEnvironmentIsTheParentsWithTheOverrides) {
    ::setenv("GRASP_SPAWN_KEPT", "kept", 1);
    ::setenv("GRASP_SPAWN_REPLACED", "old", 1);
    const auto result =
        run_process({"/bin/sh", "-c", "echo $GRASP_SPAWN_KEPT $GRASP_SPAWN_REPLACED $GRASP_SPAWN_ADDED"},
                    {std::nullopt, {{"GRASP_SPAWN_REPLACED", "new"}, {"GRASP_SPAWN_ADDED", "added"}}});
    EXPECT_EQ(result.standard_output, "kept new added\n");
    ::unsetenv("GRASP_SPAWN_KEPT");
    ::unsetenv("GRASP_SPAWN_REPLACED");
}

TEST(Spawn, TheChildStartsWithNoBlockedSignalsAndSigpipeAtItsDefault) {
    sigset_t terminate;
    sigemptyset(&terminate);
    sigaddset(&terminate, SIGTERM);
    sigset_t before;
    ASSERT_EQ(::pthread_sigmask(SIG_BLOCK, &terminate, &before), 0);
    struct sigaction ignore {
    }, previous{};
    ignore.sa_handler = SIG_IGN;
    ASSERT_EQ(::sigaction(SIGPIPE, &ignore, &previous), 0);

    const auto result = run_process({"/bin/cat", "/proc/self/status"});

    ::sigaction(SIGPIPE, &previous, nullptr);
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    ASSERT_TRUE(result.succeeded()) << result.standard_error;
    EXPECT_EQ(status_field(result.standard_output, "SigBlk").find_first_not_of("0\t "), std::string::npos)
        << "blocked: " << status_field(result.standard_output, "SigBlk");
    const unsigned long long ignored = std::stoull(status_field(result.standard_output, "SigIgn"), nullptr, 16);
    EXPECT_EQ(ignored & (1ULL << (SIGPIPE - 1)), 0U) << "SIGPIPE is still ignored";
}

// graspd starts executors while its worker threads allocate: every child must run its own program with its own
// arguments, and no descriptor another thread opened at the same moment may leak into it.
TEST(Spawn, ManyThreadsSpawnAtOnceWhileOthersAllocate) {
    const auto descriptors = [] { return run_process({"/bin/ls", "/proc/self/fd"}).standard_output; };
    const std::string alone = descriptors();
    ASSERT_FALSE(alone.empty());

    std::atomic<bool> stop{false};
    std::thread churn([&] {
        while (!stop) {
            std::vector<std::string> garbage(64, std::string(1024, 'x'));
        }
    });
    constexpr int threads = 8, spawns_each = 12;
    std::atomic<int> wrong_output{0}, leaked_descriptors{0};
    std::vector<std::thread> spawners;
    for (int t = 0; t < threads; ++t) {
        spawners.emplace_back([&, t] {
            for (int i = 0; i < spawns_each; ++i) {
                const std::string token = std::to_string(t) + "." + std::to_string(i);
                const auto echoed = run_process({"/bin/echo", token}, {std::chrono::seconds(30), {}});
                if (echoed.standard_output != token + "\n") ++wrong_output;
                if (i % 4 == 0 && descriptors() != alone) ++leaked_descriptors;
            }
        });
    }
    for (std::thread& spawner : spawners) spawner.join();
    stop = true;
    churn.join();
    EXPECT_EQ(wrong_output, 0);
    EXPECT_EQ(leaked_descriptors, 0) << "a child saw more descriptors than " << alone;
}

}  // namespace
