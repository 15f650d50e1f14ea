// Runs a command to completion: probes and conformance checks. Started through spawn() (spawn.hpp), in a process
// group of its own, so a timeout kills everything it started.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace grasp {

struct ProcessResult {
    int exit_code = -1;  // when it exited
    int signal = 0;      // when a signal ended it (SIGKILL after a timeout)
    bool timed_out = false;
    std::string standard_output;
    std::string standard_error;
    std::chrono::duration<double> elapsed{};

    bool succeeded() const { return !timed_out && signal == 0 && exit_code == 0; }
    // "exited with code 3", "killed by signal 11 (Segmentation fault)", "timed out after 10 s"
    std::string describe_end() const;
};

struct ProcessOptions {
    std::optional<std::chrono::duration<double>> timeout;
    std::vector<std::pair<std::string, std::string>> environment;  // added to (or replacing in) the parent's
};

// Runs argv[0] (a path) with `argv`, capturing both output streams. A program that cannot be executed ends with
// code 127 and says why on standard_error, as in a shell; std::system_error when no process can be made.
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

}  // namespace grasp
