// The one way this project starts a program; run_process (process.hpp), ChildProcess (child_process.hpp) and the
// tool stand-ins are built on it. Everything the child needs (argv, the environment, its standard streams) is
// prepared before fork, and between fork and exec the child makes only async-signal-safe calls: graspd and the
// tests fork from processes with running threads, where a malloc or a lock taken after fork can deadlock.
#pragma once

#include <string>
#include <sys/types.h>
#include <system_error>
#include <utility>
#include <vector>

namespace grasp {

struct SpawnOptions {
    // Added to (or replacing in) the parent's environment.
    std::vector<std::pair<std::string, std::string>> environment = {};
    // Descriptors to put in place of the child's standard streams; -1: stdin reads /dev/null, stdout and stderr
    // are the parent's.
    int standard_input = -1;
    int standard_output = -1;
    int standard_error = -1;
    // The kernel sends the child SIGTERM when the parent dies (kill -9 of the host): no child outlives it. Linux
    // ties this to the thread that spawned: spawn from a thread that lives as long as the child should.
    bool end_with_parent = false;
};

// The program could not be executed (missing, not executable...): code() is exec's errno, what() names argv[0].
class SpawnError : public std::system_error {
public:
    SpawnError(int error, const std::string& program);
    const std::string& program() const { return program_; }

private:
    std::string program_;
};

// Starts argv[0] (a path, not looked up in PATH) with `argv` in a process group of its own (its pid is the group's)
// and returns its pid once it runs the new program. Throws SpawnError when the program cannot be executed (the
// failed child is reaped), std::system_error when no process can be made, std::invalid_argument for an empty argv.
// The child starts with no blocked signals and SIGPIPE at its default, whatever the calling thread had.
pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options = {});

}  // namespace grasp
