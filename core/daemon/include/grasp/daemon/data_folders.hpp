// The folders graspd's clients may name files in (selection/data_dirs; by default the configuration's folder).
// A request's `dataset_file` or `file` is resolved here, symlinks and ".." included, and refused when it lands
// outside: the API must not read any file graspd's user can, nor tell which of them exist.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grasp::daemon {

class DataFolders {
public:
    // `folders` are absolute; each is canonicalised once here (one that does not exist is kept as written and
    // matches nothing until it does).
    explicit DataFolders(std::vector<std::filesystem::path> folders);

    // A relative `requested` resolves against the first folder that holds it (else the first folder). Throws
    // InputError on `field` when the resolved file is outside every folder, with the same words whether or not it
    // exists.
    std::filesystem::path resolve(const std::string& requested, const std::string& field) const;

    const std::vector<std::filesystem::path>& folders() const { return folders_; }

private:
    std::vector<std::filesystem::path> folders_;
};

}  // namespace grasp::daemon
