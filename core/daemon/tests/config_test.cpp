#include <grasp/daemon/config.hpp>
#include <grasp/util/installation.hpp>

#include <grasp/util/diagnostic.hpp>

#include "builtin_localisers.hpp"
#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using grasp::InputError;
using grasp::daemon::load_daemon_config;
using grasp::daemon::testing::builtin_localisers;
using grasp::harness::TemporaryFolder;

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

const std::string valid =
    "tool:\n  device: /dev/ttyUSB0\n  gripper_type: 1\n  gripper_parameters: [125, 0.085, 0.14, 0.11, 0.14, 3]\n"
    "localisation:\n"
    "  tool:\n    plugin_name: stereo_tracker_tcp\n    plugin_config_file: tracker.yaml\n"
    "    acquisition_window_s: 0.5\n"
    "  object:\n    plugin_name: static_pose\n    plugin_config_file: object.yaml\n"
    "teaching:\n  output_dir: session\n"
    "api:\n  port: 0\n";

// The first diagnostic's text ("file:line:column: error: key: message"), or "accepted".
std::string refusal(const fs::path& file) {
    try {
        load_daemon_config(file, builtin_localisers());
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
    const auto loaded = load_daemon_config(config(valid), builtin_localisers());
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

// The example users copy from docs/api.md is itself a configuration graspd takes, gripper layout included.
TEST_F(DaemonConfig, TheExampleInTheApiPageIsAccepted) {
    std::ifstream page(grasp::harness::source_dir() / "docs" / "api.md");
    std::string line, example;
    bool in_section = false, in_block = false;
    while (std::getline(page, line)) {
        if (line.rfind("## ", 0) == 0) in_section = line == "## The configuration";
        if (!in_section) continue;
        if (line.rfind("```", 0) == 0) {
            if (in_block) break;
            in_block = line == "```yaml";
            continue;
        }
        if (in_block) example += line + "\n";
    }
    ASSERT_NE(example.find("gripper_parameters"), std::string::npos) << "docs/api.md has no configuration example";
    // The files it names; their content is read when graspd starts.
    for (const char* name :
         {"cascade.yaml", "bracket.yaml", "bracket.stl", "grippers/robotiq_2f_140.yaml", "robots/ur5_with_gripper.urdf",
          "grippers/urdf/robotiq_2f_140/urdf/robotiq_arg2f_140_model.urdf"}) {
        fs::create_directories((folder.path() / name).parent_path());
        write(folder.path() / name, "");
    }
    EXPECT_EQ(refusal(config(example)), "accepted");
}

TEST_F(DaemonConfig, TheGuiSectionNamesFilesThatExistAndATcpOfSevenNumbers) {
    write(folder.path() / "part.stl", "solid part\n");
    const auto loaded = load_daemon_config(
        config(valid + "gui:\n  object_model: part.stl\n  object_scale: 0.001\n  gripper_urdf: part.stl\n"
                       "  gripper_urdf_tcp: [0, 0, 0.19, 0, 0, 0.70710678, 0.70710678]\n"),
        builtin_localisers());
    EXPECT_EQ(loaded.gui.object_model, folder.path() / "part.stl");
    EXPECT_EQ(loaded.gui.object_scale, 0.001);
    EXPECT_EQ(loaded.gui.gripper_urdf_tcp[2], 0.19);
    EXPECT_EQ(loaded.gui.registry.gripper(1)->dof_joints, std::vector<std::string>{"finger_joint"})
        << "from the registry";
    EXPECT_EQ(refusal(config(valid + "gui:\n  robot: nowhere.urdf\n")),
              (folder.path() / "graspd.yaml").string() +
                  ":18:10: error: gui/robot: no such file: " + (folder.path() / "nowhere.urdf").string());
    EXPECT_NE(refusal(config(valid + "gui:\n  gripper_urdf_tcp: [0, 0, 1]\n"))
                  .find(":18:21: error: gui/gripper_urdf_tcp: expected [x, y, z, qx, qy, qz, qw]"),
              std::string::npos);
    EXPECT_NE(refusal(config(valid + "gui:\n  camera: on\n")).find("gui/camera: unknown key"), std::string::npos);
}

// `gripper: grippers/robotiq_2f_85.yaml` read in an evaluation (among the shipped configs) and was "no such file"
// in graspd.yaml: one policy for every configuration file now.
TEST_F(DaemonConfig, AShippedGripperResolvesAsInEveryOtherConfigurationFile) {
    const auto loaded =
        load_daemon_config(config(valid + "gui:\n  gripper: grippers/robotiq_2f_85.yaml\n"), builtin_localisers());
    EXPECT_EQ(loaded.gui.gripper, grasp::installation::configs_dir() / "grippers" / "robotiq_2f_85.yaml");
    write(folder.path() / "mine.yaml", "x: 1\n");
    EXPECT_EQ(load_daemon_config(config(valid + "gui:\n  gripper: mine.yaml\n"), builtin_localisers()).gui.gripper,
              folder.path() / "mine.yaml")
        << "beside the file first";
    EXPECT_EQ(load_daemon_config(config(valid), builtin_localisers()).output_dir, folder.path() / "session")
        << "what graspd writes stays beside the file";
}

TEST_F(DaemonConfig, AnErrorNamesTheFileTheLineAndTheKey) {
    std::string wrong_gripper = valid;
    wrong_gripper.replace(wrong_gripper.find("gripper_type: 1"), 15, "gripper_type: 7");
    EXPECT_NE(refusal(config(wrong_gripper))
                  .find("graspd.yaml:3:17: error: tool/gripper_type: 7 is not a gripper type of the registry"),
              std::string::npos)
        << refusal(config(wrong_gripper));
    std::string unknown_plugin = valid;
    unknown_plugin.replace(unknown_plugin.find("plugin_name: static_pose"), 24, "plugin_name: static_posse");
    const std::string message = refusal(config(unknown_plugin));
    EXPECT_NE(message.find("graspd.yaml:11:18: error: localisation/object/plugin_name: no localisation plugin named "
                           "'static_posse' (available: static_pose, stereo_tracker_tcp)"),
              std::string::npos)
        << message;
}

// A NaN would be taught into every grasp and written to the journal as null (docs/domain.md §4).
TEST_F(DaemonConfig, NotANumberAndInfinityAreRefusedWhereANumberIsRead) {
    std::string nan_parameter = valid;
    nan_parameter.replace(nan_parameter.find("[125, 0.085"), 11, "[125, .nan");
    EXPECT_NE(refusal(config(nan_parameter))
                  .find("graspd.yaml:4:29: error: tool/gripper_parameters/1: expected a finite number, not .nan"),
              std::string::npos)
        << refusal(config(nan_parameter));
    std::string infinite_dof = valid;
    infinite_dof.replace(infinite_dof.find("device:"), 7, "dofs: [-.inf]\n  device:");
    EXPECT_NE(refusal(config(infinite_dof)).find("tool/dofs/0: expected a finite number"), std::string::npos)
        << refusal(config(infinite_dof));
    std::string nan_window = valid;
    nan_window.replace(nan_window.find("acquisition_window_s: 0.5"), 25, "acquisition_window_s: .nan");
    EXPECT_NE(
        refusal(config(nan_window)).find("localisation/tool/acquisition_window_s: expected a finite number, not .nan"),
        std::string::npos)
        << refusal(config(nan_window));
}

// graspd.yaml is read as strictly as every other file: a misspelt or repeated key is an error, not a default.
TEST_F(DaemonConfig, UnknownAndRepeatedKeysAreRefusedWithTheirLine) {
    std::string misspelt = valid;
    misspelt.replace(misspelt.find("acquisition_window_s"), 20, "acquisition_windw_s");
    EXPECT_NE(refusal(config(misspelt))
                  .find("graspd.yaml:9:5: error: localisation/tool/acquisition_windw_s: unknown key (known keys: "
                        "plugin_name, "),
              std::string::npos)
        << refusal(config(misspelt));
    EXPECT_NE(refusal(config(valid + "  porrt: 9\n")).find("api/porrt: unknown key"), std::string::npos);
    EXPECT_NE(refusal(config(valid + "extra: 1\n")).find("extra: unknown key"), std::string::npos);
    const std::string twice = valid + "  port: 8081\n";
    EXPECT_NE(
        refusal(config(twice)).find("graspd.yaml:17:3: error: api/port: key given twice in one map (first at line 16)"),
        std::string::npos)
        << refusal(config(twice));
    EXPECT_NE(refusal(config(valid + "---\ntool: {}\n")).find("a second YAML document"), std::string::npos);
}

// graspd.yaml is read by the reader every configuration file kind shares (config::Section): the same refusal of a
// list used as a key, and one wording for a number out of its range.
TEST_F(DaemonConfig, RefusalsAreWordedAsInEveryOtherConfigurationFile) {
    EXPECT_NE(refusal(config(valid + "? [a]\n: b\n")).find("expected a key's name, not a list or mapping as a key"),
              std::string::npos)
        << refusal(config(valid + "? [a]\n: b\n"));
    std::string long_window = valid;
    long_window.replace(long_window.find("acquisition_window_s: 0.5"), 25, "acquisition_window_s: 61");
    EXPECT_NE(refusal(config(long_window))
                  .find("graspd.yaml:9:27: error: localisation/tool/acquisition_window_s: must be from 0 to 60 s"),
              std::string::npos)
        << refusal(config(long_window));
    std::string far_port = valid;
    far_port.replace(far_port.find("port: 0"), 7, "port: 70000");
    EXPECT_NE(refusal(config(far_port)).find("api/port: must be from 0 to 65535"), std::string::npos)
        << refusal(config(far_port));
    std::string no_device = valid;
    no_device.replace(no_device.find("  device: /dev/ttyUSB0\n"), 23, "");
    EXPECT_NE(refusal(config(no_device)).find("tool/device: required key is missing"), std::string::npos)
        << refusal(config(no_device));
}

TEST_F(DaemonConfig, GripperParametersMustFitTheRegistrysLayout) {
    std::string five = valid;
    five.replace(five.find(", 3]"), 4, "]");
    EXPECT_NE(refusal(config(five))
                  .find("graspd.yaml:4:23: error: tool/gripper_parameters: gripper type 1 "
                        "(parallel_two_finger) takes 6 parameters [force, velocity, "
                        "pre_grasp_width, grasp_width, release_width, grasping_model], got 5"),
              std::string::npos)
        << refusal(config(five));
    std::string suction = valid;
    suction.replace(suction.find("gripper_type: 1"), 15, "gripper_type: 3");
    suction.replace(suction.find("[125, 0.085, 0.14, 0.11, 0.14, 3]"), 33, "[0.01]");
    EXPECT_NE(refusal(config(suction)).find("(suction_cup) takes 2 parameters [cup_radius, approach_distance], got 1"),
              std::string::npos)
        << refusal(config(suction));
}

TEST_F(DaemonConfig, AnEmptyOutputFolderIsRefused) {
    std::string empty = valid;
    empty.replace(empty.find("output_dir: session"), 19, "output_dir: \"\"");
    EXPECT_NE(refusal(config(empty)).find("teaching/output_dir: empty"), std::string::npos) << refusal(config(empty));
}

TEST_F(DaemonConfig, DataFoldersDefaultToTheFilesFolderAndResolveBesideIt) {
    EXPECT_EQ(load_daemon_config(config(valid), builtin_localisers()).data_dirs, std::vector<fs::path>{folder.path()});
    const auto named =
        load_daemon_config(config(valid + "selection:\n  data_dirs: [data, /srv/parts]\n  max_pending_requests: 4\n"),
                           builtin_localisers());
    EXPECT_EQ(named.data_dirs, (std::vector<fs::path>{folder.path() / "data", "/srv/parts"}));
    EXPECT_EQ(named.max_pending_requests, 4u);
    EXPECT_NE(refusal(config(valid + "selection:\n  data_dirs: data\n")).find("selection/data_dirs: expected a list"),
              std::string::npos);
}

TEST_F(DaemonConfig, ListeningBeyondLoopbackNeedsAToken) {
    const std::string open_to_all = valid + "  address: 0.0.0.0\n";
    EXPECT_NE(refusal(config(open_to_all)).find("needs api/token"), std::string::npos) << refusal(config(open_to_all));
    const auto with_token = load_daemon_config(config(open_to_all + "  token: s3cret\n"), builtin_localisers());
    EXPECT_EQ(with_token.token, "s3cret");
}

}  // namespace
