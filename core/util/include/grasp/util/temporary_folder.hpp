// A folder of its own under the system's temporary folder, removed with everything in it when the object goes:
// scratch space that a crash of the code using it cannot leave behind, as long as the owner outlives that code
// (a parent process for its children).
#pragma once

#include <filesystem>
#include <string>

namespace grasp {

class TemporaryFolder {
public:
    // Makes <temp>/<prefix>XXXXXX (mkdtemp: mode 0700, a name nobody else has). Throws std::system_error.
    explicit TemporaryFolder(const std::string& prefix);
    ~TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace grasp
