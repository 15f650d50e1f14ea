#include <grasp/util/mapped_file.hpp>

#include <grasp/util/diagnostic.hpp>

#include <boost/interprocess/exceptions.hpp>

#include <sys/mman.h>

namespace grasp {

MappedFile::MappedFile(const std::filesystem::path& file) {
    auto refuse = [&](const std::string& why) { return InputError({{Severity::error, {file, 0, 0}, "", why}}); };
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) throw refuse("cannot open the file (not a regular file)");
    if (std::filesystem::file_size(file, error) == 0 && !error) return;  // nothing to map; an empty text
    try {
        mapping_ = boost::interprocess::file_mapping(file.c_str(), boost::interprocess::read_only);
        // Populated up front: one call maps the whole file instead of a page fault per 4 KiB.
        region_ =
            boost::interprocess::mapped_region(mapping_, boost::interprocess::read_only, 0, 0, nullptr, MAP_POPULATE);
    } catch (const boost::interprocess::interprocess_exception& e) {
        throw refuse(std::string("cannot read the file: ") + e.what());
    }
    // (A file truncated while mapped would fault; datasets are replaced by rename, which leaves the mapped inode
    // whole.)
    text_ = std::string_view(static_cast<const char*>(region_.get_address()), region_.get_size());
}

}  // namespace grasp
