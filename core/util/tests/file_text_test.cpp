// Reading a whole file: a copy outlives the file being truncated underneath (a mapping would fault with SIGBUS),
// and each reason a file cannot be read is named.
#include <grasp/util/file_text.hpp>

#include <grasp/util/diagnostic.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <array>
#include <fstream>

#include <grp.h>
#include <sys/wait.h>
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

// Root reads any file, so under root (as CI runs) the reading is done by a child that has become nobody.
TEST(FileText, AFileWithoutReadPermissionIsNamedSo) {
    grasp::harness::TemporaryFolder folder;
    fs::permissions(folder.path(), fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    const fs::path locked = folder.path() / "locked.yaml";
    std::ofstream(locked) << "a: 1\n";
    fs::permissions(locked, fs::perms::none);
    auto reasons = [&] { return why_not(locked, FileAccess::map) + "\n" + why_not(locked, FileAccess::copy); };
    std::string answer;
    if (::geteuid() != 0) {
        answer = reasons();
    } else {
        int pipe_ends[2];
        ASSERT_EQ(::pipe(pipe_ends), 0);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            ::close(pipe_ends[0]);
            const uid_t nobody = 65534;
            const std::string text =
                ::setgroups(0, nullptr) == 0 && ::setgid(nobody) == 0 && ::setuid(nobody) == 0 ? reasons() : "setuid";
            const bool written = ::write(pipe_ends[1], text.data(), text.size()) == static_cast<ssize_t>(text.size());
            ::_exit(written ? 0 : 1);
        }
        ::close(pipe_ends[1]);
        std::array<char, 512> buffer{};
        for (ssize_t n; (n = ::read(pipe_ends[0], buffer.data(), buffer.size())) > 0;) answer.append(buffer.data(), n);
        ::close(pipe_ends[0]);
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << answer;
        ASSERT_NE(answer, "setuid") << "root could not become nobody to read the file";
    }
    const std::size_t split = answer.find('\n');
    ASSERT_NE(split, std::string::npos) << answer;
    for (const std::string& reason : {answer.substr(0, split), answer.substr(split + 1)}) {
        EXPECT_EQ(reason.rfind("cannot read the file: ", 0), 0u) << reason;
        EXPECT_NE(reason.find("ermission denied"), std::string::npos) << reason;
    }
}

}  // namespace
