// PUT /localisation/<role>'s engine: what it refuses, and that a refusal writes nothing.
#include <grasp/daemon/localisation_editor.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const grasp::plugins::Catalog& localisers() {
    static const auto catalog =
        grasp::plugins::Catalog::scan({grasp::harness::builtin_plugin("grasp_localisation_static_pose"),
                                       grasp::harness::builtin_plugin("grasp_localisation_stereo_tracker_tcp"),
                                       grasp::harness::builtin_plugin("grasp_localisation_object_registration")},
                                      std::chrono::seconds(10), grasp::harness::probe_helper());
    return catalog;
}

class Editor : public ::testing::Test {
protected:
    Editor() {
        config.file = folder.path() / "graspd.yaml";
        std::ofstream(config.file) << "localisation:\n  tool: {plugin_name: static_pose}\n  object: {plugin_name: "
                                      "static_pose}\n";
        for (grasp::daemon::LocaliserConfig* l : {&config.tool_localiser, &config.object_localiser}) {
            l->plugin = *localisers().find("static_pose");
            l->plugin_config = {{"position", {0, 0, 0}}, {"orientation", {0, 0, 0, 1}}};
        }
    }
    json request(const std::string& executor) const {
        return {{"plugin_name", "static_pose"},
                {"config", {{"position", {0, 0, 0.1}}, {"orientation", {0, 0, 0, 1}}}},
                {"executor_cmd", executor}};
    }
    std::string graspd_yaml() const { return grasp::config::read_text_file(config.file); }

    grasp::harness::TemporaryFolder folder;
    grasp::daemon::DaemonConfig config;
};

// Any local process reaches a loopback API without a token, and graspd runs executor_cmd through /bin/sh at its
// next start: without api/token the commands are not the API's to change.
TEST_F(Editor, ACommandChangesOnlyWithTheTokenAndARefusalWritesNothing) {
    const std::string before = graspd_yaml();
    grasp::daemon::LocalisationEditor open(config, localisers());
    const auto refused = open.save("tool", request("touch /tmp/graspd-was-here"));
    EXPECT_EQ(refused.status, 403u) << refused.body.dump();
    EXPECT_EQ(refused.body["field"], "executor_cmd");
    EXPECT_EQ(graspd_yaml(), before);
    EXPECT_FALSE(fs::exists(folder.path() / "tool_localiser.yaml")) << "nothing written for a refused request";
    EXPECT_EQ(open.save("tool", request("")).status, 200u) << "the same (empty) command is no change";

    config.token = "secret";
    grasp::daemon::LocalisationEditor guarded(config, localisers());
    EXPECT_EQ(guarded.save("tool", request("systemctl start tracker")).status, 200u);
    EXPECT_NE(graspd_yaml().find("systemctl start tracker"), std::string::npos);
    const auto huge = guarded.save("tool", request(std::string(600000, 'x')));
    EXPECT_EQ(huge.status, 400u) << "exec would fail with E2BIG at run time";
}

// The tracker's port and calibration lived in tracker.yaml; switching the tool to static_pose wrote static_pose's
// configuration into it, and switching back found nothing of the tracker's.
TEST_F(Editor, EachPluginKeepsItsOwnFileSoSwitchingAndBackLosesNothing) {
    std::ofstream(config.file) << "localisation:\n  tool: {plugin_name: stereo_tracker_tcp, plugin_config_file: "
                                  "tracker.yaml}\n  object: {plugin_name: static_pose}\n";
    const json tracker = {{"port", 7123}, {"marker_to_tcp", {{"position", {0, 0, 0.05}}}}};
    std::ofstream(folder.path() / "tracker.yaml") << grasp::config::json_to_yaml(tracker);
    config.tool_localiser.plugin = *localisers().find("stereo_tracker_tcp");
    config.tool_localiser.plugin_config = tracker;
    config.tool_localiser.plugin_config_file = folder.path() / "tracker.yaml";
    const std::string tracker_file = grasp::config::read_text_file(folder.path() / "tracker.yaml");
    grasp::daemon::LocalisationEditor editor(config, localisers());

    ASSERT_EQ(editor.save("tool", request("")).status, 200u);
    EXPECT_EQ(grasp::config::read_text_file(folder.path() / "tracker.yaml"), tracker_file) << "the tracker's file kept";
    EXPECT_TRUE(fs::exists(folder.path() / "tool_static_pose.yaml"));
    EXPECT_NE(graspd_yaml().find("plugin_config_file: tool_static_pose.yaml"), std::string::npos)
        << "a path beside graspd.yaml stays relative: " << graspd_yaml();
    EXPECT_EQ(editor.describe()["roles"]["tool"]["configs"]["stereo_tracker_tcp"], tracker)
        << "the GUI is offered the tracker's own configuration when it switches back";

    const auto back = editor.save("tool", {{"plugin_name", "stereo_tracker_tcp"}, {"config", tracker}});
    ASSERT_EQ(back.status, 200u) << back.body.dump();
    EXPECT_NE(graspd_yaml().find("plugin_config_file: tracker.yaml"), std::string::npos) << graspd_yaml();
    EXPECT_EQ(grasp::config::yaml_to_json(grasp::config::load_yaml_file(folder.path() / "tracker.yaml"),
                                          folder.path() / "tracker.yaml")
                  .json,
              tracker);
}

// The answer said "applies when graspd next starts"; the next start then failed on the model.
TEST_F(Editor, AConfigurationThePluginCannotStartWithIsRefusedBeforeItIsSaved) {
    const std::string before = graspd_yaml();
    grasp::daemon::LocalisationEditor editor(config, localisers());
    const auto refused = editor.save("object", {{"plugin_name", "object_registration"},
                                                {"config", {{"model", "nowhere.stl"}, {"scene_file", "s.pcd"}}}});
    EXPECT_EQ(refused.status, 400u) << refused.body.dump();
    EXPECT_EQ(refused.body["field"], "config");
    EXPECT_NE(refused.body["error"].get<std::string>().find("graspd could not start object_registration"),
              std::string::npos)
        << refused.body.dump();
    EXPECT_NE(refused.body["error"].get<std::string>().find("nowhere.stl"), std::string::npos) << refused.body.dump();
    EXPECT_EQ(graspd_yaml(), before);
    EXPECT_FALSE(fs::exists(folder.path() / "object_object_registration.yaml"));
}

// graspd.yaml moved away: the answer was a 500, yet the plugin's file had been rewritten already.
TEST_F(Editor, WhenGraspdYamlCannotBeRewrittenThePluginsFileIsNotWrittenEither) {
    grasp::daemon::LocalisationEditor editor(config, localisers());
    fs::rename(config.file, folder.path() / "moved.yaml");
    const auto failed = editor.save("tool", request(""));
    EXPECT_EQ(failed.status, 500u) << failed.body.dump();
    EXPECT_NE(failed.body["error"].get<std::string>().find("nothing was written"), std::string::npos);
    EXPECT_FALSE(fs::exists(folder.path() / "tool_static_pose.yaml"));
}

}  // namespace
