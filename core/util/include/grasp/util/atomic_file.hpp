// The one way files are written: into a temporary beside the target, flushed to disk, then renamed over it, so a
// reader (or a crash) never sees a half-written file.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace grasp {

// An existing target keeps its mode (and, when the writer may set it, its owner); a new one gets 0666 less the
// umask. A symlink is followed: the file it names is replaced and the link stays. Anything else at the path (a
// directory, a device, a FIFO, a socket) is refused. Throws std::system_error naming the file when any step fails;
// the target is then left untouched.
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

// A folder written whole: `write` fills a new folder beside `target`, which then takes target's place in one rename
// (an exchange when target exists, whose old contents are then removed), so a reader sees the old folder or the new
// one, never a mix. When `write` throws, the new folder is removed and target is untouched. Throws std::system_error
// naming the folder when a step fails. The caller decides whether what is at target may be replaced.
void write_folder_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path& folder)>& write);

// Whether two paths name the same file (through links, "..", or hard links), whether or not it exists yet: an output
// that is one of a command's inputs would overwrite what the user wrote.
bool is_same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace grasp
