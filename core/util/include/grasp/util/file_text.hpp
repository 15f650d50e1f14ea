// A file's whole text, read one of two ways. Mapped: large datasets are parsed where the page cache holds them,
// without copying them into (and first zeroing) a buffer of the same size. Copied: for files someone else may
// truncate while they are read (graspd reads files its clients name), where a mapped page past the new end would
// kill the process with SIGBUS (docs/decisions/0017-copy-what-others-may-truncate.md).
#pragma once

#include <boost/interprocess/file_mapping.hpp>
#include <boost/interprocess/mapped_region.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace grasp {

enum class FileAccess {
    map,   // the reader's own files: fastest
    copy,  // files others may change underneath: a shrinking file gives a shorter text, never a fault
};

// Why `file` cannot be read as a file ("no such file", "a folder, not a file", "not a regular file" for a device or a
// FIFO, ...), or nothing when it is a regular file: the one wording of every reader that names a file's problem.
std::optional<std::string> not_a_regular_file(const std::filesystem::path& file);

// The size of a regular file; throws InputError naming the file and what it is instead (missing, a folder, a device
// or a FIFO, unreadable metadata).
std::uintmax_t regular_file_size(const std::filesystem::path& file);

// The whole file, copied; throws InputError naming the file and why it cannot be read.
std::string read_whole_file(const std::filesystem::path& file);

class FileText {
public:
    // Throws InputError naming the file and why it cannot be read (missing, a folder, no permission, ...).
    FileText(const std::filesystem::path& file, FileAccess access);
    FileText(const FileText&) = delete;
    FileText& operator=(const FileText&) = delete;

    std::string_view text() const { return text_; }

private:
    boost::interprocess::file_mapping mapping_;
    boost::interprocess::mapped_region region_;
    std::string copy_;
    std::string_view text_;
};

}  // namespace grasp
