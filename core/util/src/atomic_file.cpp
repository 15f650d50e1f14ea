#include <grasp/util/atomic_file.hpp>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <fcntl.h>
#include <string>
#include <system_error>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace grasp {

namespace {
[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path) {
    throw std::system_error(errno, std::generic_category(), what + " '" + path.string() + "'");
}

class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    ~Descriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }
    int release() { return std::exchange(fd_, -1); }

private:
    int fd_;
};
// The file to replace: `target`, or the file a symlink at `target` names (the link stays). Refuses anything but a
// regular file or nothing; returns the existing file's status, if any.
std::optional<struct stat> file_to_replace(std::filesystem::path& target) {
    struct stat status {};
    if (::lstat(target.c_str(), &status) != 0) {
        if (errno == ENOENT) return std::nullopt;
        fail("cannot inspect", target);
    }
    if (S_ISLNK(status.st_mode)) {
        std::error_code error;
        const std::filesystem::path named = std::filesystem::weakly_canonical(target, error);
        if (error) throw std::system_error(error, "cannot follow the symlink '" + target.string() + "'");
        target = named;
        if (::stat(target.c_str(), &status) != 0) {
            if (errno == ENOENT) return std::nullopt;  // a dangling link: its file is created
            fail("cannot inspect", target);
        }
    }
    if (!S_ISREG(status.st_mode)) {
        errno = EINVAL;
        fail("refusing to replace what is not a regular file:", target);
    }
    return status;
}

// A new file beside `target`, created with mode 0666 less the umask, as any program's output would be.
int create_temporary(const std::filesystem::path& target, std::filesystem::path& temporary) {
    const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
    std::random_device entropy;
    for (int attempt = 0; attempt < 100; ++attempt) {
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, "%08x", entropy());
        temporary = folder / ("." + target.filename().string() + ".tmp." + suffix);
        const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST) return fd;
    }
    return -1;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& requested, std::string_view contents) {
    std::filesystem::path target = requested;
    const std::optional<struct stat> existing = file_to_replace(target);
    std::filesystem::path temporary;
    Descriptor file(create_temporary(target, temporary));
    if (file.get() < 0) fail("cannot create a temporary file beside", target);
    auto discard = [&](const std::string& what) {
        const int saved = errno;
        ::unlink(temporary.c_str());
        errno = saved;
        fail(what, target);
    };
    for (std::size_t written = 0; written < contents.size();) {
        const ssize_t n = ::write(file.get(), contents.data() + written, contents.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) discard("cannot write");
        written += static_cast<std::size_t>(n);
    }
    if (existing) {
        // The replacement keeps what the user set on the file; the owner only when we may (as root).
        if (::fchmod(file.get(), existing->st_mode & 07777) != 0) discard("cannot keep the mode of");
        if (::fchown(file.get(), existing->st_uid, existing->st_gid) != 0 && errno != EPERM) {
            discard("cannot keep the owner of");
        }
    }
    if (::fsync(file.get()) != 0) discard("cannot flush");
    if (::close(file.release()) != 0) discard("cannot close");
    if (::rename(temporary.c_str(), target.c_str()) != 0) discard("cannot replace");
    // Make the rename itself durable.
    const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
    Descriptor directory(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (directory.get() >= 0) ::fsync(directory.get());
}

void write_folder_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path& folder)>& write) {
    const std::filesystem::path parent = target.parent_path().empty() ? "." : target.parent_path();
    std::string pattern = (parent / ("." + target.filename().string() + ".new.XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) fail("cannot create a folder beside", target);
    const std::filesystem::path staged = pattern;
    std::error_code ignored;
    try {
        write(staged);
        struct stat existing {};
        const bool replacing = ::lstat(target.c_str(), &existing) == 0;
        if (replacing && !S_ISDIR(existing.st_mode)) {
            errno = ENOTDIR;
            fail("refusing to replace what is not a folder:", target);
        }
        // mkdtemp makes the folder 0700; the output gets what the old one had, or what a new folder would.
        const mode_t umask_now = ::umask(0);
        ::umask(umask_now);
        ::chmod(staged.c_str(), replacing ? existing.st_mode & 07777 : 0777 & ~umask_now);
        const unsigned flags = replacing ? RENAME_EXCHANGE : RENAME_NOREPLACE;
        if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, target.c_str(), flags) != 0) fail("cannot replace", target);
    } catch (...) {
        std::filesystem::remove_all(staged, ignored);
        throw;
    }
    // After an exchange the old contents are at the staged name.
    std::filesystem::remove_all(staged, ignored);
    Descriptor directory(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (directory.get() >= 0) ::fsync(directory.get());
}

bool is_same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code error;
    if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error)) {
        return std::filesystem::equivalent(a, b, error);
    }
    return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
}

}  // namespace grasp
