#include <grasp/util/file_text.hpp>

#include <grasp/util/diagnostic.hpp>

#include <boost/interprocess/exceptions.hpp>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

namespace grasp {

namespace {

InputError refusal(const std::filesystem::path& file, const std::string& why) {
    return InputError({{Severity::error, {file, 0, 0}, "", why}});
}

// Reads to the end rather than to the size seen first: the file may shrink or grow meanwhile.
std::string copy_of(const std::filesystem::path& file, std::uintmax_t size_hint) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw refusal(file, std::string("cannot read the file: ") + std::strerror(errno));
    std::string text;
    text.resize(static_cast<std::size_t>(size_hint) + 1);
    std::size_t used = 0;
    for (;;) {
        if (used == text.size()) text.resize(text.size() * 2);
        const ssize_t got = ::read(fd, text.data() + used, text.size() - used);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            const int error = errno;
            ::close(fd);
            throw refusal(file, std::string("cannot read the file: ") + std::strerror(error));
        }
        if (got == 0) break;
        used += static_cast<std::size_t>(got);
    }
    ::close(fd);
    text.resize(used);
    return text;
}

}  // namespace

std::optional<std::string> not_a_regular_file(const std::filesystem::path& file) {
    std::error_code error;
    const auto status = std::filesystem::status(file, error);
    if (status.type() == std::filesystem::file_type::not_found) return "no such file";
    if (error) return "cannot read the file: " + error.message();
    if (status.type() == std::filesystem::file_type::directory) return "a folder, not a file";
    if (status.type() != std::filesystem::file_type::regular) return "not a regular file";
    return std::nullopt;
}

std::uintmax_t regular_file_size(const std::filesystem::path& file) {
    if (const auto why = not_a_regular_file(file)) throw refusal(file, *why);
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(file, error);
    if (error) throw refusal(file, "cannot read the file: " + error.message());
    return size;
}

std::string read_whole_file(const std::filesystem::path& file) { return copy_of(file, regular_file_size(file)); }

FileText::FileText(const std::filesystem::path& file, FileAccess access) {
    const std::uintmax_t size = regular_file_size(file);
    if (access == FileAccess::copy) {
        copy_ = copy_of(file, size);
        text_ = copy_;
        return;
    }
    if (size == 0) {
        // Nothing to map, but the permission still counts: an unreadable empty file is not an empty text.
        if (::access(file.c_str(), R_OK) != 0)
            throw refusal(file, std::string("cannot read the file: ") + std::strerror(errno));
        return;
    }
    try {
        mapping_ = boost::interprocess::file_mapping(file.c_str(), boost::interprocess::read_only);
        // Populated up front: one call maps the whole file instead of a page fault per 4 KiB.
        region_ =
            boost::interprocess::mapped_region(mapping_, boost::interprocess::read_only, 0, 0, nullptr, MAP_POPULATE);
    } catch (const boost::interprocess::interprocess_exception& e) {
        throw refusal(file, std::string("cannot read the file: ") + e.what());
    }
    text_ = std::string_view(static_cast<const char*>(region_.get_address()), region_.get_size());
}

}  // namespace grasp
