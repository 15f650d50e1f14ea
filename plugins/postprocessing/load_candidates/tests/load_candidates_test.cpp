#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace grasp;
namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

std::string candidate(int id, double x) {
    return "candidate_" + std::to_string(id) +
           ":\n  method: {type: 2}\n  gripper: {type: 1, parameters: [1], DOFs: []}\n"
           "  position: {x: " +
           std::to_string(x) + ", y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n";
}

harness::ProcessedDataset load(const fs::path& folder, const nlohmann::json& config,
                               const std::vector<dataset::Candidate>& input = {}) {
    plugins::HostOptions options;
    options.config_dir = folder;
    return harness::process(*harness::make_instance(GRASP_PLUGIN_FILE, config, options), input);
}

TEST(LoadCandidates, MergesFilesInOrderAfterTheInputAndRenumbers) {
    harness::TemporaryFolder folder;
    write_file(folder.path() / "bracket" / "file_0.yaml", candidate(0, 0.1) + candidate(1, 0.2));
    write_file(folder.path() / "bracket" / "file_1.yaml", candidate(0, 0.3));
    const auto result = load(folder.path(), {{"model_file_name", "bracket"}, {"number_of_files", 2}},
                             {harness::make_candidate({9, 9, 9})});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    ASSERT_EQ(result.candidates.size(), 4u);
    const std::vector<double> xs{9, 0.1, 0.2, 0.3};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(result.candidates[i].id, "candidate_" + std::to_string(i));
        EXPECT_DOUBLE_EQ(result.candidates[i].pose.position.x(), xs[i]);
    }
    EXPECT_EQ(result.origins[1], "file_0.yaml:candidate_0");
    EXPECT_EQ(result.origins[3], "file_1.yaml:candidate_0");
}

TEST(LoadCandidates, DatasetPathAndPrefixNameOtherFolders) {
    harness::TemporaryFolder data;
    harness::TemporaryFolder config;
    write_file(data.path() / "part" / "demo_0.yaml", candidate(5, 0.5));
    const auto result = load(
        config.path(),
        {{"model_file_name", "part"}, {"ns_filename_of_candidate", "demo_"}, {"dataset_path", data.path().string()}});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    ASSERT_EQ(result.candidates.size(), 1u);
    EXPECT_EQ(result.candidates[0].id, "candidate_0");
}

TEST(LoadCandidates, AMissingOrInvalidFileStopsWithTheReadersMessage) {
    harness::TemporaryFolder folder;
    write_file(folder.path() / "bracket" / "file_0.yaml", candidate(0, 0.1));
    const auto missing = load(folder.path(), {{"model_file_name", "bracket"}, {"number_of_files", 2}});
    EXPECT_EQ(missing.status, GRASP_ERROR_IO);
    EXPECT_NE(missing.message.find("file_1.yaml"), std::string::npos) << missing.message;
    write_file(folder.path() / "bracket" / "file_1.yaml", "candidate_0:\n  method: {type: x}\n");
    const auto invalid = load(folder.path(), {{"model_file_name", "bracket"}, {"number_of_files", 2}});
    EXPECT_EQ(invalid.status, GRASP_ERROR_IO);
    EXPECT_NE(invalid.message.find("file_1.yaml:2:"), std::string::npos) << invalid.message;
    EXPECT_NE(invalid.message.find("candidate_0/method/type"), std::string::npos) << invalid.message;
}

TEST(LoadCandidates, RefusesBadConfigs) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"number_of_files", 0}}), plugins::PluginError);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"ns_filename_of_candidate", "a/b"}}),
                 plugins::PluginError);
}

}  // namespace
