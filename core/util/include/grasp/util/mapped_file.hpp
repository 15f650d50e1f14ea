// A file's bytes mapped read-only into memory: large datasets are parsed where the page cache holds them, without
// copying them into (and first zeroing) a buffer of the same size.
#pragma once

#include <boost/interprocess/file_mapping.hpp>
#include <boost/interprocess/mapped_region.hpp>

#include <filesystem>
#include <string_view>

namespace grasp {

class MappedFile {
public:
    // Throws InputError naming the file when it cannot be opened or read.
    explicit MappedFile(const std::filesystem::path& file);
    std::string_view text() const { return text_; }

private:
    boost::interprocess::file_mapping mapping_;
    boost::interprocess::mapped_region region_;
    std::string_view text_;
};

}  // namespace grasp
