// The one way files are written: into a temporary beside the target, flushed to disk, then renamed over it, so a
// reader (or a crash) never sees a half-written file.
#pragma once

#include <filesystem>
#include <string_view>

namespace grasp {

// Throws std::system_error naming the file when any step fails; the target is then left untouched.
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

}  // namespace grasp
