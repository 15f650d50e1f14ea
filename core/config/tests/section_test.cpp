#include <grasp/config/section.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using grasp::Diagnostic;
using grasp::config::Section;

struct Read {
    explicit Read(const std::string& text) : root(YAML::Load(text)) {}
    std::string said() const {
        std::string all;
        for (const Diagnostic& d : diagnostics) all += d.to_string() + "\n";
        return all;
    }
    fs::path file = fs::temp_directory_path() / "section_test.yaml";
    YAML::Node root;
    std::vector<Diagnostic> diagnostics;
};

TEST(Section, ListsGiveEachItemWithItsKeyPath) {
    Read read("tool:\n  dofs: [0.1, 0.2]\n  none: ~\n");
    Section tool = Section(read.root, "", read.file, read.diagnostics).section("tool");
    const auto items = tool.items("dofs", "numbers");
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[1].first, "dofs/1");
    EXPECT_EQ(items[1].second.as<double>(), 0.2);
    EXPECT_TRUE(tool.items("none", "numbers").empty());
    EXPECT_TRUE(tool.items("absent", "numbers").empty());
    EXPECT_TRUE(read.diagnostics.empty()) << read.said();
}

TEST(Section, ListsRefuseWhatIsNoListAndItemsThatAreNoNumbersByLineAndKey) {
    Read read("tool:\n  dofs: 0.1\n  parameters:\n    - 1\n    - x\n    - .nan\n");
    Section tool = Section(read.root, "", read.file, read.diagnostics).section("tool");
    EXPECT_TRUE(tool.numbers("dofs").empty());
    EXPECT_EQ(tool.numbers("parameters").size(), 3u);
    const std::string said = read.said();
    EXPECT_NE(said.find("section_test.yaml:2:9: error: tool/dofs: expected a list of numbers"), std::string::npos)
        << said;
    EXPECT_NE(said.find(":5:7: error: tool/parameters/1: expected a number"), std::string::npos) << said;
    EXPECT_NE(said.find(":6:7: error: tool/parameters/2: expected a finite number, not .nan"), std::string::npos)
        << said;
}

TEST(Section, FilesResolveBesideTheFileAndMissingOnesAreNamed) {
    const fs::path folder = fs::temp_directory_path() / "section_test_files";
    fs::create_directories(folder);
    std::ofstream(folder / "here.yaml") << "a: 1\n";
    Read read("logs: [here.yaml, gone.yaml, [x]]\n");
    read.file = folder / "evaluation.yaml";
    Section top(read.root, "", read.file, read.diagnostics);
    const auto found = top.files("logs", "trial log files");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0], folder / "here.yaml");
    const std::string said = read.said();
    EXPECT_NE(said.find("logs/1: "), std::string::npos) << said;
    EXPECT_NE(said.find("gone.yaml"), std::string::npos) << said;
    EXPECT_NE(said.find("logs/2: expected a path"), std::string::npos) << said;
    fs::remove_all(folder);
}

}  // namespace
