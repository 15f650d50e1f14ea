#include <grasp/util/child_process.hpp>

#include <grasp/util/spawn.hpp>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <system_error>
#include <thread>
#include <unistd.h>

namespace grasp {

ChildProcess::ChildProcess(std::vector<std::string> argv, Options options) {
    if (argv.empty()) throw std::invalid_argument("ChildProcess: empty command");
    if (options.through_shell) argv = {"/bin/sh", "-c", argv.front()};
    int fds[2] = {-1, -1};
    if (options.capture_output && ::pipe2(fds, O_CLOEXEC) != 0) {
        throw std::system_error(errno, std::generic_category(), "pipe");
    }
    SpawnOptions spawning{.environment = std::move(options.environment), .end_with_parent = true};
    if (options.capture_output) {
        spawning.standard_output = fds[1];
    } else if (options.output_to_stderr) {
        spawning.standard_output = STDERR_FILENO;
    }
    try {
        pid_ = spawn(argv, spawning);
    } catch (...) {
        if (options.capture_output) {
            ::close(fds[0]);
            ::close(fds[1]);
        }
        throw;
    }
    if (options.capture_output) {
        ::close(fds[1]);
        output_ = fds[0];
    }
}

ChildProcess::~ChildProcess() {
    stop();
    if (output_ >= 0) ::close(output_);
}

std::optional<std::string> ChildProcess::read_line(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        if (const auto end = buffer_.find('\n'); end != std::string::npos) {
            std::string line = buffer_.substr(0, end);
            buffer_.erase(0, end + 1);
            return line;
        }
        if (output_ < 0) return std::nullopt;
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return std::nullopt;
        pollfd fd{output_, POLLIN, 0};
        const int ready = ::poll(&fd, 1, static_cast<int>(left.count()));
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) return std::nullopt;
        char chunk[4096];
        const ssize_t n = ::read(output_, chunk, sizeof chunk);
        if (n <= 0) {
            ::close(output_);
            output_ = -1;
            continue;
        }
        buffer_.append(chunk, static_cast<std::size_t>(n));
    }
}

std::optional<std::string> ChildProcess::wait_for_line(const std::string& prefix, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        const auto line = read_line(left);
        if (!line) return std::nullopt;
        if (line->rfind(prefix, 0) == 0) return line->substr(prefix.size());
    }
    return std::nullopt;
}

bool ChildProcess::running() {
    if (status_ || pid_ < 0) return false;  // reaped, or stopped
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return true;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    return false;
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
    if (pid_ < 0) return;
    if (running()) {
        ::kill(-pid_, SIGTERM);
        const auto deadline = std::chrono::steady_clock::now() + grace;
        while (running() && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    // The group, even when the child itself has ended: whatever it started goes too.
    ::kill(-pid_, SIGKILL);
    if (!status_) {
        int status = 0;
        ::waitpid(pid_, &status, 0);
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    }
    pid_ = -1;
}

}  // namespace grasp
