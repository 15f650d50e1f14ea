// A long-lived child process in a process group of its own: servers, simulators, the localisation executors. Its
// standard output can be read line by line with a timeout; ending it signals the whole group, so nothing it started
// outlives it, and it is sent SIGTERM if its parent dies first (kill -9 of the host). (run_process in process.hpp
// is for commands that run to completion.)
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace grasp {

class ChildProcess {
public:
    struct Options {
        bool capture_output = true;     // else stdout is inherited (or goes to stderr, below)
        bool output_to_stderr = false;  // without capture: its stdout joins stderr, keeping the parent's stdout clean
        bool through_shell = false;     // argv is one command line for /bin/sh -c (the config's executor_cmd)
        std::vector<std::pair<std::string, std::string>> environment = {};
    };

    // Starts it (through spawn(), spawn.hpp); throws SpawnError when the program cannot be executed,
    // std::system_error when no process can be made.
    ChildProcess(std::vector<std::string> argv, Options options);
    explicit ChildProcess(std::vector<std::string> argv) : ChildProcess(std::move(argv), Options{}) {}
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    int pid() const { return pid_; }
    // The next line it printed, or nothing when `timeout` passed or its output ended first.
    std::optional<std::string> read_line(std::chrono::milliseconds timeout);
    // Reads lines until one starts with `prefix`; returns the rest of it.
    std::optional<std::string> wait_for_line(const std::string& prefix, std::chrono::milliseconds timeout);
    // Whether it is still running (reaps it when it has ended).
    bool running();
    // Its exit code once ended (-signal when a signal ended it).
    std::optional<int> exit_status() const { return status_; }
    // SIGTERM to the group, SIGKILL to it after `grace`; waits for the child. Safe to call again.
    void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

private:
    int pid_ = -1, output_ = -1;
    std::string buffer_;
    std::optional<int> status_;
};

}  // namespace grasp
