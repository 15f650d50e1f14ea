// Where graspd's clients may name files: inside the data folders, after symlinks and "..", and nowhere else, with
// one answer for outside files whether or not they exist.
#include <grasp/daemon/data_folders.hpp>

#include <grasp/util/diagnostic.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using grasp::daemon::DataFolders;

std::string refusal(const DataFolders& folders, const std::string& requested) {
    try {
        folders.resolve(requested, "dataset_file");
        return "";
    } catch (const grasp::InputError& e) {
        EXPECT_EQ(e.diagnostics().front().key, "dataset_file");
        return e.diagnostics().front().message;
    }
}

class DataFoldersTest : public ::testing::Test {
protected:
    DataFoldersTest() {
        fs::create_directories(root() / "data" / "parts");
        fs::create_directories(root() / "more");
        fs::create_directories(root() / "private");
        std::ofstream(root() / "data" / "parts" / "bracket.yaml") << "{}\n";
        std::ofstream(root() / "more" / "gear.yaml") << "{}\n";
        std::ofstream(root() / "private" / "secret.yaml") << "{}\n";
    }
    fs::path root() const { return fs::canonical(folder.path()); }
    grasp::harness::TemporaryFolder folder;
};

TEST_F(DataFoldersTest, FilesInsideAnyFolderResolveAndRelativeOnesFindTheirFolder) {
    const DataFolders folders({root() / "data", root() / "more"});
    EXPECT_EQ(folders.resolve("parts/bracket.yaml", "f"), root() / "data" / "parts" / "bracket.yaml");
    EXPECT_EQ(folders.resolve("gear.yaml", "f"), root() / "more" / "gear.yaml") << "found in the second folder";
    EXPECT_EQ(folders.resolve((root() / "more" / "gear.yaml").string(), "f"), root() / "more" / "gear.yaml");
    EXPECT_EQ(folders.resolve("new.yaml", "f"), root() / "data" / "new.yaml") << "a missing file: the first folder";
}

TEST_F(DataFoldersTest, OutsideFilesAreRefusedAlikeWhetherOrNotTheyExist) {
    const DataFolders folders({root() / "data"});
    const std::string existing = refusal(folders, (root() / "private" / "secret.yaml").string());
    const std::string missing = refusal(folders, (root() / "private" / "absent.yaml").string());
    EXPECT_NE(existing.find("is outside graspd's data folders (selection/data_dirs)"), std::string::npos) << existing;
    EXPECT_EQ(existing.substr(existing.find("' ")), missing.substr(missing.find("' "))) << "no existence oracle";
    EXPECT_FALSE(refusal(folders, "/etc/shadow").empty());
    EXPECT_FALSE(refusal(folders, "../private/secret.yaml").empty()) << "'..' climbs out";
    EXPECT_FALSE(refusal(folders, "parts/../../private/secret.yaml").empty());
    EXPECT_FALSE(refusal(folders, (root() / "data").string()).empty()) << "the folder itself is no file in it";
    EXPECT_FALSE(refusal(folders, (root() / "data-other" / "x.yaml").string()).empty())
        << "a folder whose name only starts the same is another folder";
}

TEST_F(DataFoldersTest, ASymlinkOutOfAFolderIsRefusedAndOneWithinIsFollowed) {
    fs::create_symlink(root() / "private" / "secret.yaml", root() / "data" / "leak.yaml");
    fs::create_directory_symlink(root() / "private", root() / "data" / "door");
    fs::create_symlink(root() / "data" / "parts" / "bracket.yaml", root() / "data" / "alias.yaml");
    const DataFolders folders({root() / "data"});
    EXPECT_FALSE(refusal(folders, "leak.yaml").empty());
    EXPECT_FALSE(refusal(folders, "door/secret.yaml").empty());
    EXPECT_EQ(folders.resolve("alias.yaml", "f"), root() / "data" / "parts" / "bracket.yaml");
}

TEST_F(DataFoldersTest, NoFoldersMeansNoFileCanBeNamed) {
    const DataFolders folders({});
    EXPECT_NE(
        refusal(folders, (root() / "data" / "parts" / "bracket.yaml").string()).find("names no selection/data_dirs"),
        std::string::npos);
}

}  // namespace
