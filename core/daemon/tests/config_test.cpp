#include <grasp/daemon/config.hpp>

#include <grasp/util/diagnostic.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using grasp::InputError;
using grasp::daemon::load_daemon_config;
using grasp::harness::TemporaryFolder;

const grasp::plugins::Catalog& localisers() {
    static const auto catalog =
        grasp::plugins::Catalog::scan({grasp::harness::builtin_plugin("grasp_localisation_static_pose"),
                                       grasp::harness::builtin_plugin("grasp_localisation_stereo_tracker_tcp")},
                                      std::chrono::seconds(10), grasp::harness::probe_helper());
    return catalog;
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

const std::string valid =
    "tool:\n  device: /dev/ttyUSB0\n  gripper_type: 1\n"
    "localisation:\n"
    "  tool:\n    plugin_name: stereo_tracker_tcp\n    plugin_config_file: tracker.yaml\n"
    "    acquisition_window_s: 0.5\n"
    "  object:\n    plugin_name: static_pose\n    plugin_config_file: object.yaml\n"
    "teaching:\n  output_dir: session\n"
    "api:\n  port: 0\n";

// The first diagnostic's text ("file:line:column: error: key: message"), or "accepted".
std::string refusal(const fs::path& file) {
    try {
        load_daemon_config(file, localisers());
    } catch (const InputError& e) {
        return e.diagnostics().empty() ? e.what() : e.diagnostics().front().to_string();
    }
    return "accepted";
}

class DaemonConfig : public ::testing::Test {
protected:
    void SetUp() override {
        write(folder.path() / "tracker.yaml", "port: 5555\n");
        write(folder.path() / "object.yaml", "position: [0.5, 0, 0.02]\n");
    }
    fs::path config(const std::string& text) {
        const fs::path file = folder.path() / "graspd.yaml";
        write(file, text);
        return file;
    }
    TemporaryFolder folder;
};

TEST_F(DaemonConfig, ReadsTheToolTheLocalisersAndResolvesPathsBesideTheFile) {
    const auto loaded = load_daemon_config(config(valid), localisers());
    EXPECT_EQ(loaded.tool.device, "/dev/ttyUSB0");
    EXPECT_EQ(loaded.tool.baud, 115200);
    EXPECT_EQ(loaded.tool_localiser.plugin.name, "stereo_tracker_tcp");
    EXPECT_EQ(loaded.tool_localiser.acquisition_window_s, 0.5);
    EXPECT_EQ(loaded.tool_localiser.plugin_config.at("port"), 5555);
    EXPECT_EQ(loaded.object_localiser.plugin.name, "static_pose");
    EXPECT_EQ(loaded.output_dir, folder.path() / "session");
    EXPECT_EQ(loaded.port, 0);
    EXPECT_EQ(loaded.listen_address, "127.0.0.1");
}

TEST_F(DaemonConfig, AnErrorNamesTheFileTheLineAndTheKey) {
    std::string wrong_gripper = valid;
    wrong_gripper.replace(wrong_gripper.find("gripper_type: 1"), 15, "gripper_type: 7");
    EXPECT_NE(refusal(config(wrong_gripper)).find("graspd.yaml:3:17: error: tool/gripper_type: must be in 1..3"),
              std::string::npos)
        << refusal(config(wrong_gripper));
    std::string unknown_plugin = valid;
    unknown_plugin.replace(unknown_plugin.find("plugin_name: static_pose"), 24, "plugin_name: static_posse");
    const std::string message = refusal(config(unknown_plugin));
    EXPECT_NE(message.find("graspd.yaml:10:18: error: localisation/object/plugin_name: no localisation plugin named "
                           "'static_posse' (available: static_pose, stereo_tracker_tcp)"),
              std::string::npos)
        << message;
}

// A NaN would be taught into every grasp and written to the journal as null (docs/domain.md §4).
TEST_F(DaemonConfig, NotANumberAndInfinityAreRefusedWhereANumberIsRead) {
    std::string nan_parameter = valid;
    nan_parameter.replace(nan_parameter.find("gripper_type: 1\n"), 16,
                          "gripper_type: 1\n  gripper_parameters: [125, .nan, 0.14]\n");
    EXPECT_NE(refusal(config(nan_parameter))
                  .find("graspd.yaml:4:29: error: tool/gripper_parameters/1: expected a finite number, not .nan"),
              std::string::npos)
        << refusal(config(nan_parameter));
    std::string infinite_dof = valid;
    infinite_dof.replace(infinite_dof.find("gripper_type: 1\n"), 16, "gripper_type: 1\n  dofs: [-.inf]\n");
    EXPECT_NE(refusal(config(infinite_dof)).find("tool/dofs/0: expected a finite number"), std::string::npos)
        << refusal(config(infinite_dof));
    std::string nan_window = valid;
    nan_window.replace(nan_window.find("acquisition_window_s: 0.5"), 25, "acquisition_window_s: .nan");
    EXPECT_NE(refusal(config(nan_window)).find("localisation/tool/acquisition_window_s: must be in [0, 60]"),
              std::string::npos)
        << refusal(config(nan_window));
}

TEST_F(DaemonConfig, ListeningBeyondLoopbackNeedsAToken) {
    const std::string open_to_all = valid + "  address: 0.0.0.0\n";
    EXPECT_NE(refusal(config(open_to_all)).find("needs api/token"), std::string::npos) << refusal(config(open_to_all));
    const auto with_token = load_daemon_config(config(open_to_all + "  token: s3cret\n"), localisers());
    EXPECT_EQ(with_token.token, "s3cret");
}

}  // namespace
