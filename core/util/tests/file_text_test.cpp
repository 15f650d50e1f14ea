// Reading a whole file: a copy outlives the file being truncated underneath (a mapping would fault with SIGBUS),
// and each reason a file cannot be read is named.
#include <grasp/util/file_text.hpp>

#include <grasp/util/diagnostic.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using grasp::FileAccess;
using grasp::FileText;

std::string why_not(const fs::path& file, FileAccess access) {
    try {
        FileText text(file, access);
        return "read";
    } catch (const grasp::InputError& e) {
        return e.diagnostics().front().message;
    }
}

TEST(FileText, ACopyIsWholeAfterTheFileIsTruncated) {
    grasp::harness::TemporaryFolder folder;
    const fs::path file = folder.path() / "big.yaml";
    const std::string written(3 << 20, 'x');  // several pages, so a mapping would span them
    std::ofstream(file) << written;
    const FileText copy(file, FileAccess::copy);
    fs::resize_file(file, 0);
    ASSERT_EQ(copy.text().size(), written.size());
    EXPECT_EQ(copy.text().back(), 'x') << "the last page is still there: reading it would be SIGBUS if mapped";
    EXPECT_EQ(FileText(file, FileAccess::copy).text(), "");
}

TEST(FileText, BothWaysReadTheSameText) {
    grasp::harness::TemporaryFolder folder;
    const fs::path file = folder.path() / "a.yaml";
    std::ofstream(file) << "candidate_0: {}\n";
    EXPECT_EQ(FileText(file, FileAccess::map).text(), FileText(file, FileAccess::copy).text());
    EXPECT_EQ(grasp::read_whole_file(file), "candidate_0: {}\n");
    std::ofstream(folder.path() / "empty.yaml").close();
    EXPECT_EQ(FileText(folder.path() / "empty.yaml", FileAccess::map).text(), "");
}

TEST(FileText, EachReasonAFileCannotBeReadIsNamed) {
    grasp::harness::TemporaryFolder folder;
    for (const FileAccess access : {FileAccess::map, FileAccess::copy}) {
        EXPECT_EQ(why_not(folder.path() / "absent.yaml", access), "no such file");
        EXPECT_EQ(why_not(folder.path(), access), "a folder, not a file");
        EXPECT_EQ(why_not("/dev/null", access), "not a regular file");
    }
}

TEST(FileText, AFileWithoutReadPermissionIsNamedSo) {
    grasp::harness::TemporaryFolder folder;
    if (::geteuid() == 0) GTEST_SKIP() << "root reads files without permission; the permission case needs a user";
    const fs::path locked = folder.path() / "locked.yaml";
    std::ofstream(locked) << "a: 1\n";
    fs::permissions(locked, fs::perms::none);
    for (const FileAccess access : {FileAccess::map, FileAccess::copy}) {
        EXPECT_EQ(why_not(locked, access).rfind("cannot read the file: ", 0), 0u) << why_not(locked, access);
    }
}

}  // namespace
