#include <grasp/util/process.hpp>

#include <grasp/util/spawn.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>

namespace grasp {

std::string ProcessResult::describe_end() const {
    if (timed_out) {
        return "timed out after " + std::to_string(static_cast<long>(std::lround(elapsed.count()))) + " s";
    }
    if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
    return "exited with code " + std::to_string(exit_code);
}

namespace {

// Both ends are closed when it goes, whichever way run_process leaves.
struct Pipe {
    int read = -1;
    int write = -1;
    Pipe() {
        int fds[2];
        if (::pipe2(fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
        read = fds[0];
        write = fds[1];
    }
    ~Pipe() {
        close(read);
        close(write);
    }
    Pipe(const Pipe&) = delete;
    Pipe& operator=(const Pipe&) = delete;
    static void close(int& fd) {
        if (fd >= 0) ::close(fd);
        fd = -1;
    }
};

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
    if (argv.empty()) throw std::invalid_argument("run_process: empty command");
    Pipe out;
    Pipe err;
    const auto start = std::chrono::steady_clock::now();
    ProcessResult result;
    pid_t pid = -1;
    try {
        pid = spawn(argv,
                    {.environment = options.environment, .standard_output = out.write, .standard_error = err.write});
    } catch (const SpawnError& error) {
        result.exit_code = 127;
        result.standard_error = std::string(error.what()) + "\n";
        result.elapsed = std::chrono::steady_clock::now() - start;
        return result;
    }
    Pipe::close(out.write);
    Pipe::close(err.write);

    std::array<Pipe*, 2> pipes{&out, &err};
    std::array<pollfd, 2> fds{pollfd{out.read, POLLIN, 0}, pollfd{err.read, POLLIN, 0}};
    std::array<std::string*, 2> sinks{&result.standard_output, &result.standard_error};
    int open_streams = 2;
    while (open_streams > 0) {
        int wait_ms = -1;
        if (options.timeout) {
            const auto left = *options.timeout - (std::chrono::steady_clock::now() - start);
            if (left.count() <= 0) {
                result.timed_out = true;
                break;
            }
            wait_ms = static_cast<int>(std::ceil(std::chrono::duration<double, std::milli>(left).count()));
        }
        const int ready = ::poll(fds.data(), fds.size(), wait_ms);
        if (ready < 0 && errno == EINTR) continue;
        if (ready < 0) break;
        for (std::size_t i = 0; i < fds.size(); ++i) {
            if (fds[i].fd < 0 || fds[i].revents == 0) continue;
            char buffer[4096];
            const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
            if (n > 0) {
                sinks[i]->append(buffer, static_cast<std::size_t>(n));
            } else if (n == 0 || errno != EINTR) {
                Pipe::close(pipes[i]->read);
                fds[i].fd = -1;
                --open_streams;
            }
        }
    }
    Pipe::close(out.read);
    Pipe::close(err.read);
    // A child may close its output and go on running: the timeout still holds until it is reaped.
    int status = 0;
    for (;;) {
        if (result.timed_out) ::kill(-pid, SIGKILL);
        const bool block = result.timed_out || !options.timeout;
        const pid_t reaped = ::waitpid(pid, &status, block ? 0 : WNOHANG);
        if (reaped == pid || (reaped < 0 && errno != EINTR)) break;
        if (reaped == 0) {
            if (options.timeout && std::chrono::steady_clock::now() - start >= *options.timeout) {
                result.timed_out = true;
            } else {
                ::usleep(2000);
            }
        }
    }
    // Whatever the child left in its group (grandchildren) does not outlive it.
    ::kill(-pid, SIGKILL);
    result.elapsed = std::chrono::steady_clock::now() - start;
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    return result;
}

}  // namespace grasp
