// Files the API sends whole (a part's mesh, a URDF, a package's meshes), read once and shared: every answer in flight
// points at one immutable copy instead of reading its own. Thirty clients that asked for a 19 MB mesh and never read
// the answer held thirty copies (581 MB) before.
#pragma once

#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace grasp::web {

class SharedFiles {
public:
    // The file's bytes, read again when its size or modification time changed since the last read. Throws
    // InputError naming the file when it cannot be read.
    std::shared_ptr<const std::string> read(const std::filesystem::path& file);

private:
    struct Copy {
        std::uintmax_t size = 0;
        std::timespec modified{};
        std::shared_ptr<const std::string> bytes;
    };
    std::mutex mutex_;
    std::map<std::filesystem::path, Copy> copies_;
};

}  // namespace grasp::web
