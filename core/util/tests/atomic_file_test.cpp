#include <grasp/util/atomic_file.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include <sys/stat.h>

namespace {

std::string contents(const std::filesystem::path& file) {
    std::ifstream stream(file);
    std::ostringstream text;
    text << stream.rdbuf();
    return text.str();
}

std::size_t entries(const std::filesystem::path& folder) {
    std::size_t count = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++count;
    return count;
}

TEST(AtomicFile, ReplacesTheTargetAndLeavesNothingBehind) {
    grasp::harness::TemporaryFolder folder;
    const auto target = folder.path() / "data.yaml";
    grasp::write_file_atomically(target, "first\n");
    grasp::write_file_atomically(target, "second\n");
    EXPECT_EQ(contents(target), "second\n");
    EXPECT_EQ(entries(folder.path()), 1u);
}

TEST(AtomicFile, AFailureNamesTheFileAndKeepsTheOldContents) {
    grasp::harness::TemporaryFolder folder;
    const auto target = folder.path() / "data.yaml";
    grasp::write_file_atomically(target, "kept\n");
    std::filesystem::create_directory(folder.path() / "occupied");
    // Renaming a file over a non-empty directory fails after the temporary was written.
    std::ofstream(folder.path() / "occupied" / "x") << "x";
    try {
        grasp::write_file_atomically(folder.path() / "occupied", "lost\n");
        FAIL() << "expected a system_error";
    } catch (const std::system_error& e) {
        EXPECT_NE(std::string(e.what()).find("occupied"), std::string::npos);
    }
    EXPECT_EQ(contents(target), "kept\n");
    EXPECT_EQ(entries(folder.path()), 2u) << "the temporary file must be removed";
    EXPECT_THROW(grasp::write_file_atomically(folder.path() / "no" / "such" / "dir.yaml", "x"), std::system_error);
}

mode_t mode_of(const std::filesystem::path& file) {
    struct stat status {};
    EXPECT_EQ(::lstat(file.c_str(), &status), 0);
    return status.st_mode;
}

// A device node, a FIFO or a directory at the output path is not a file to replace: `-o /dev/null` must not
// turn the machine's /dev/null into a regular file.
TEST(AtomicFile, ATargetThatIsNotARegularFileIsRefusedAndLeftAlone) {
    grasp::harness::TemporaryFolder folder;
    const auto fifo = folder.path() / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    try {
        grasp::write_file_atomically(fifo, "x");
        FAIL() << "expected a system_error";
    } catch (const std::system_error& e) {
        EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("fifo"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(S_ISFIFO(mode_of(fifo)));
    EXPECT_EQ(entries(folder.path()), 1u) << "no temporary is left behind";
    std::filesystem::create_directory(folder.path() / "empty");
    EXPECT_THROW(grasp::write_file_atomically(folder.path() / "empty", "x"), std::system_error);
    EXPECT_TRUE(std::filesystem::is_directory(folder.path() / "empty"));
}

TEST(AtomicFile, ASymlinkIsFollowedTheFileItNamesIsReplacedAndTheLinkStays) {
    grasp::harness::TemporaryFolder folder;
    std::filesystem::create_directory(folder.path() / "real");
    const auto file = folder.path() / "real" / "data.yaml";
    grasp::write_file_atomically(file, "old\n");
    const auto link = folder.path() / "data.yaml";
    std::filesystem::create_symlink("real/data.yaml", link);
    grasp::write_file_atomically(link, "new\n");
    EXPECT_TRUE(std::filesystem::is_symlink(link));
    EXPECT_EQ(contents(file), "new\n");
    EXPECT_EQ(entries(folder.path() / "real"), 1u);
}

TEST(AtomicFile, AnExistingFileKeepsItsModeAndANewOneHonoursTheUmask) {
    grasp::harness::TemporaryFolder folder;
    const auto secret = folder.path() / "secret.yaml";
    grasp::write_file_atomically(secret, "a\n");
    ASSERT_EQ(::chmod(secret.c_str(), 0600), 0);
    grasp::write_file_atomically(secret, "b\n");
    EXPECT_EQ(mode_of(secret) & 07777, 0600u);

    const mode_t previous = ::umask(077);
    grasp::write_file_atomically(folder.path() / "fresh.yaml", "c\n");
    ::umask(previous);
    EXPECT_EQ(mode_of(folder.path() / "fresh.yaml") & 07777, 0600u);
    const mode_t open = ::umask(022);
    grasp::write_file_atomically(folder.path() / "shared.yaml", "d\n");
    ::umask(open);
    EXPECT_EQ(mode_of(folder.path() / "shared.yaml") & 07777, 0644u);
}

}  // namespace
