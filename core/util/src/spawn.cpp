#include <grasp/util/spawn.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string_view>

extern char** environ;

namespace grasp {

SpawnError::SpawnError(int error, const std::string& program) :
    std::system_error(error, std::generic_category(), "cannot execute " + program), program_(program) {}

namespace {

// Null-terminated arrays of pointers into strings that live as long as the object, built before fork.
class CStringArray {
public:
    void add(std::string value) { strings_.push_back(std::move(value)); }
    char** terminated() {
        pointers_.clear();
        for (std::string& value : strings_) pointers_.push_back(value.data());
        pointers_.push_back(nullptr);
        return pointers_.data();
    }

private:
    std::vector<std::string> strings_;
    std::vector<char*> pointers_;
};

CStringArray merged_environment(const std::vector<std::pair<std::string, std::string>>& overrides) {
    CStringArray result;
    for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) {
        const std::string_view variable(*entry);
        const std::string_view name = variable.substr(0, variable.find('='));
        bool replaced = false;
        for (const auto& [override_name, value] : overrides) replaced = replaced || override_name == name;
        if (!replaced) result.add(std::string(variable));
    }
    for (const auto& [name, value] : overrides) result.add(name + "=" + value);
    return result;
}

class Descriptor {
public:
    explicit Descriptor(int fd = -1) : fd_(fd) {}
    ~Descriptor() { reset(); }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }
    void reset() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

private:
    int fd_;
};

// Makes `fd` the child's descriptor `target`, inheritable across exec. Async-signal-safe.
bool install(int fd, int target) {
    if (fd == target) {
        const int flags = ::fcntl(fd, F_GETFD);
        return flags >= 0 && ::fcntl(fd, F_SETFD, flags & ~FD_CLOEXEC) == 0;
    }
    return ::dup2(fd, target) == target;
}

struct ChildPlan {
    char** argv;
    char** envp;
    int streams[3];
    bool end_with_parent;
    pid_t parent;
    int report;  // write end of the close-on-exec pipe on which exec's errno travels back
};

[[noreturn]] void become_child(const ChildPlan& plan) {
    int error = 0;
    ::setpgid(0, 0);
    if (plan.end_with_parent) {
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (::getppid() != plan.parent) ::_exit(127);  // the parent died before prctl
    }
    sigset_t none;
    ::sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    ::sigaction(SIGPIPE, &default_action, nullptr);
    for (int target = 0; target < 3 && error == 0; ++target) {
        if (plan.streams[target] >= 0 && !install(plan.streams[target], target)) error = errno;
    }
    if (error == 0) {
        ::execve(plan.argv[0], plan.argv, plan.envp);
        error = errno;
    }
    [[maybe_unused]] const ssize_t sent = ::write(plan.report, &error, sizeof error);
    ::_exit(127);
}

// exec's errno from the child, or 0 once exec closed the pipe.
int exec_outcome(int report) {
    int error = 0;
    for (;;) {
        const ssize_t n = ::read(report, &error, sizeof error);
        if (n < 0 && errno == EINTR) continue;
        return n == static_cast<ssize_t>(sizeof error) ? error : 0;
    }
}

}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options) {
    if (argv.empty()) throw std::invalid_argument("spawn: empty command");
    CStringArray arguments;
    for (const std::string& argument : argv) arguments.add(argument);
    CStringArray environment = merged_environment(options.environment);
    Descriptor null_input(options.standard_input < 0 ? ::open("/dev/null", O_RDONLY | O_CLOEXEC) : -1);
    int report_pipe[2];
    if (::pipe2(report_pipe, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
    Descriptor report_read(report_pipe[0]);
    Descriptor report_write(report_pipe[1]);
    const ChildPlan plan{arguments.terminated(),
                         environment.terminated(),
                         {options.standard_input >= 0 ? options.standard_input : null_input.get(),
                          options.standard_output, options.standard_error},
                         options.end_with_parent,
                         ::getpid(),
                         report_write.get()};

    const pid_t pid = ::fork();
    if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
    if (pid == 0) become_child(plan);
    ::setpgid(pid, pid);  // also here, so the group exists whichever side runs first
    report_write.reset();
    if (const int error = exec_outcome(report_read.get()); error != 0) {
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        throw SpawnError(error, argv.front());
    }
    return pid;
}

}  // namespace grasp
