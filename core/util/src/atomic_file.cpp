#include <grasp/util/atomic_file.hpp>

#include <cerrno>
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
}  // namespace

void write_file_atomically(const std::filesystem::path& target, std::string_view contents) {
    const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
    Descriptor file(::mkstemp(pattern.data()));
    const std::filesystem::path temporary = pattern;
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
    if (::fchmod(file.get(), 0644) != 0 || ::fsync(file.get()) != 0) discard("cannot flush");
    if (::close(file.release()) != 0) discard("cannot close");
    if (::rename(temporary.c_str(), target.c_str()) != 0) discard("cannot replace");
    // Make the rename itself durable.
    Descriptor directory(::open(folder.c_str(), O_RDONLY | O_DIRECTORY));
    if (directory.get() >= 0) ::fsync(directory.get());
}

}  // namespace grasp
