// The synthesis job reader (config::Section): what it refuses and how it says so, without running a plugin.
#include <grasp/synthesis/synthesis_job.hpp>

#include "strict_file_test.hpp"

namespace {

const grasp::plugins::Catalog no_plugins;

class SynthesisJobTest : public StrictFileTest {
protected:
    SynthesisJobTest() :
        StrictFileTest("job.yaml",
                       [](const std::filesystem::path& file) { grasp::synthesis::load_job(file, no_plugins); }) {}
};

// YAML allows a list as a key; yaml-cpp's as<std::string>() on it threw a conversion error that no caller expected
// (the crash class fuzz_configs found in the evaluation reader).
TEST_F(SynthesisJobTest, AListUsedAsAKeyIsRefusedAtItsLine) {
    const std::string said = refusal("plugin: antipodal\n? [a, b]\n: c\n");
    EXPECT_NE(said.find("job.yaml:2:3: error: expected a key's name, not a list or mapping as a key"),
              std::string::npos)
        << said;
}

TEST_F(SynthesisJobTest, EveryErrorNamesItsLineAndKeyInTheFilesOrder) {
    const std::string said =
        refusal("colour: red\nplugin: [antipodal]\nmax_candidates: 0\nmesh_scale: 0\noutput: {}\n");
    const auto at = [&](const std::string& text) { return said.find(text); };
    ASSERT_NE(at(":1:1: error: colour: unknown key (known keys: plugin, config,"), std::string::npos) << said;
    ASSERT_NE(at(":2:9: error: plugin: expected the name of a synthesis plugin"), std::string::npos) << said;
    ASSERT_NE(at(":3:17: error: max_candidates: must be from 1 to 10000000"), std::string::npos) << said;
    ASSERT_NE(at(":4:13: error: mesh_scale: must be from 0.000001 to 1000"), std::string::npos) << said;
    ASSERT_NE(at(":5:9: error: output: expected text, not a list or mapping"), std::string::npos) << said;
    EXPECT_LT(at(":1:1: error"), at(":2:9: error"));
    EXPECT_LT(at(":3:17: error"), at(":4:13: error"));
    EXPECT_NE(at("error: mesh: required key is missing"), std::string::npos) << said;
}

// One policy for relative paths in every configuration file: beside the file, then among the shipped configs.
TEST_F(SynthesisJobTest, AShippedGripperIsFoundByItsPathUnderTheConfigs) {
    const std::string said =
        refusal("plugin: antipodal\nmesh: meshes/cylinder.stl\ngripper: grippers/robotiq_2f_85.yaml\n");
    EXPECT_EQ(said.find("no such file"), std::string::npos) << said;
}

}  // namespace
