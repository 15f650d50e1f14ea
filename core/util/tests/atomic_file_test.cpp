#include <grasp/util/atomic_file.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <system_error>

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

}  // namespace
