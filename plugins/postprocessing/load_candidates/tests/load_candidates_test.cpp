#include "plugin_harness.hpp"

#include <grasp/plugins/candidate_views.hpp>

#include <gtest/gtest.h>

#include <array>
#include <fstream>

using namespace grasp;
namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

std::string candidate(int id, double x) {
    return "candidate_" + std::to_string(id) + ":\n  method: {type: 2}\n  gripper: {type: 1, parameters: [1], DOFs: []}\n"
           "  position: {x: " + std::to_string(x) + ", y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n";
}

struct Loaded {
    grasp_status status;
    std::string message;
    std::vector<dataset::Candidate> candidates;
    std::vector<std::string> origins;
};

Loaded load(const fs::path& folder, const nlohmann::json& config, const std::vector<dataset::Candidate>& input = {}) {
    plugins::HostOptions options;
    options.config_dir = folder;
    const auto loader = harness::make_instance(GRASP_PLUGIN_FILE, config, options);
    const plugins::CandidateViews views(input);
    plugins::CandidateCollector collector(&input, &views);
    const grasp_dataset_view view{sizeof(grasp_dataset_view), 0, "test", views.array()};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    Loaded result;
    result.status = loader->interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID)
                        .process(loader->raw(), &view, collector.sink(), &message);
    result.message = text.data();
    result.candidates = std::move(collector.candidates());
    result.origins = collector.origins();
    return result;
}

TEST(LoadCandidates, MergesFilesInOrderAfterTheInputAndRenumbers) {
    harness::TemporaryFolder folder;
    write_file(folder.path() / "bracket" / "file_0.yaml", candidate(0, 0.1) + candidate(1, 0.2));
    write_file(folder.path() / "bracket" / "file_1.yaml", candidate(0, 0.3));
    const Loaded result = load(folder.path(), {{"model_file_name", "bracket"}, {"number_of_files", 2}},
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
    const Loaded result = load(config.path(), {{"model_file_name", "part"}, {"ns_filename_of_candidate", "demo_"},
                                               {"dataset_path", data.path().string()}});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    ASSERT_EQ(result.candidates.size(), 1u);
    EXPECT_EQ(result.candidates[0].id, "candidate_0");
}

TEST(LoadCandidates, AMissingOrInvalidFileStopsWithTheReadersMessage) {
    harness::TemporaryFolder folder;
    write_file(folder.path() / "bracket" / "file_0.yaml", candidate(0, 0.1));
    const Loaded missing = load(folder.path(), {{"model_file_name", "bracket"}, {"number_of_files", 2}});
    EXPECT_EQ(missing.status, GRASP_ERROR_IO);
    EXPECT_NE(missing.message.find("file_1.yaml"), std::string::npos) << missing.message;
    write_file(folder.path() / "bracket" / "file_1.yaml", "candidate_0:\n  method: {type: x}\n");
    const Loaded invalid = load(folder.path(), {{"model_file_name", "bracket"}, {"number_of_files", 2}});
    EXPECT_EQ(invalid.status, GRASP_ERROR_IO);
    EXPECT_NE(invalid.message.find("file_1.yaml:2:"), std::string::npos) << invalid.message;
    EXPECT_NE(invalid.message.find("candidate_0/method/type"), std::string::npos) << invalid.message;
}

TEST(LoadCandidates, RefusesBadConfigs) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"number_of_files", 0}}), plugins::PluginError);
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"ns_filename_of_candidate", "a/b"}}), plugins::PluginError);
}

}  // namespace
