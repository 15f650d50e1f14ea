#include <grasp/web/shared_files.hpp>

#include <grasp/util/diagnostic.hpp>
#include <grasp/util/file_text.hpp>

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

namespace grasp::web {

std::shared_ptr<const std::string> SharedFiles::read(const std::filesystem::path& file) {
    struct stat status {};
    if (::stat(file.c_str(), &status) != 0) {
        throw InputError(
            {{Severity::error, {file, 0, 0}, "", std::string("cannot read the file: ") + std::strerror(errno)}});
    }
    const auto same_time = [&](const std::timespec& t) {
        return t.tv_sec == status.st_mtim.tv_sec && t.tv_nsec == status.st_mtim.tv_nsec;
    };
    std::lock_guard<std::mutex> lock(mutex_);
    Copy& copy = copies_[file];
    if (!copy.bytes || copy.size != static_cast<std::uintmax_t>(status.st_size) || !same_time(copy.modified)) {
        // Copied, not mapped: the file may be rewritten while clients still read the old answer.
        copy.bytes = std::make_shared<const std::string>(read_whole_file(file));
        copy.size = static_cast<std::uintmax_t>(status.st_size);
        copy.modified = status.st_mtim;
    }
    return copy.bytes;
}

}  // namespace grasp::web
