// PUT /localisation/<role>'s engine: what it refuses, and that a refusal writes nothing.
#include <grasp/daemon/localisation_editor.hpp>

#include <grasp/config/yaml_file.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const grasp::plugins::Catalog& localisers() {
    static const auto catalog =
        grasp::plugins::Catalog::scan({grasp::harness::builtin_plugin("grasp_localisation_static_pose")},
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

}  // namespace
