#include <grasp/daemon/data_folders.hpp>

#include <grasp/util/diagnostic.hpp>

#include <algorithm>

namespace grasp::daemon {

namespace fs = std::filesystem;

namespace {

bool is_inside(const fs::path& file, const fs::path& folder) {
    const auto [folder_end, file_at] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
    return folder_end == folder.end() && file_at != file.end();
}

}  // namespace

DataFolders::DataFolders(std::vector<fs::path> folders) {
    for (const fs::path& folder : folders) {
        std::error_code error;
        const fs::path canonical = fs::canonical(folder, error);
        folders_.push_back(error ? folder.lexically_normal() : canonical);
    }
}

fs::path DataFolders::resolve(const std::string& requested, const std::string& field) const {
    auto refuse = [&](const std::string& why) {
        return InputError({{Severity::error, {}, field, "'" + requested + "' " + why}});
    };
    if (folders_.empty()) throw refuse("cannot be read: graspd.yaml names no selection/data_dirs");
    fs::path candidate = fs::path(requested);
    if (candidate.is_relative()) {
        const auto holder = std::find_if(folders_.begin(), folders_.end(), [&](const fs::path& folder) {
            std::error_code error;
            return fs::exists(folder / candidate, error);
        });
        candidate = (holder == folders_.end() ? folders_.front() : *holder) / candidate;
    }
    std::error_code error;
    const fs::path resolved = fs::weakly_canonical(candidate, error);
    const bool allowed = !error && std::any_of(folders_.begin(), folders_.end(),
                                               [&](const fs::path& folder) { return is_inside(resolved, folder); });
    if (!allowed) throw refuse("is outside graspd's data folders (selection/data_dirs)");
    return resolved;
}

}  // namespace grasp::daemon
