// The page VIEWER writes: the GUI's markup with its style, its script and the data inlined (nothing fetched, so it
// opens from a file or a mail), candidates passed through unchanged, and data that cannot close the script it sits in.
// The GUI is a stand-in folder here; the browser tests open a page made with the real one (hosts/web-gui/tests).
#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <sys/wait.h>

using namespace grasp;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = text.find(what, at)) != std::string::npos; at += what.size()) ++n;
    return n;
}

class ViewerStep : public ::testing::Test {
protected:
    void SetUp() override {
        fs::create_directories(web);
        write(web / "index.html",
              "<html><head><link rel=\"stylesheet\" href=\"app.css\">\n<script type=\"module\" src=\"app.js\"></script>"
              "</head><body></body></html>");
        write(web / "app.css", "body { margin: 0 }");
        write(web / "app.js", "const closing = '</script>'; console.log(closing);");
        ::setenv("GRASP_WEB_DIR", web.c_str(), 1);
        write(folder.path() / "part.stl", "solid part\nendsolid part\n");
        write(folder.path() / "jaws.yaml", "name: jaws\ngripper_type: 1\nfinger: {length_m: 0.05}\n");
    }
    void TearDown() override { ::unsetenv("GRASP_WEB_DIR"); }

    // The JSON inside <script id="grasp-embedded">, with "<\/" turned back into "</".
    static nlohmann::json embedded(std::string page) {
        const std::string open = "<script type=\"application/json\" id=\"grasp-embedded\">";
        const auto begin = page.find(open) + open.size();
        std::string text = page.substr(begin, page.find("</script>", begin) - begin);
        for (std::size_t at = 0; (at = text.find("<\\/", at)) != std::string::npos;) text.replace(at, 3, "</");
        return nlohmann::json::parse(text);
    }

    harness::TemporaryFolder folder;
    fs::path web = folder.path() / "web";
    plugins::HostOptions options = [this] {
        plugins::HostOptions o;
        o.config_dir = folder.path();
        return o;
    }();
};

TEST_F(ViewerStep, WritesOneSelfContainedPageAndPassesEveryCandidateThrough) {
    auto a = harness::make_candidate({0.1, 0, 0});
    auto b = harness::make_candidate({0, 0.2, 0});
    b.id = "candidate_1";
    b.extras.push_back({"", "quality", YAML::Load("0.9")});
    const auto step = harness::make_instance(GRASP_PLUGIN_FILE,
                                             {{"path", {{"object_models_file_path", folder.path().string()}}},
                                              {"object_file_name", "part.stl"},
                                              {"object_scale", 0.001},
                                              {"gripper_file_name", "jaws.yaml"},
                                              {"output_file", "look.html"}},
                                             options);
    const auto result = harness::process(*step, {a, b});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    ASSERT_EQ(result.candidates.size(), 2u);
    EXPECT_EQ(result.candidates[1].pose.position, b.pose.position);
    const std::string page = read(folder.path() / "look.html");
    EXPECT_EQ(page.find("src=\"app.js\""), std::string::npos) << "nothing may be fetched";
    EXPECT_EQ(page.find("href=\"app.css\""), std::string::npos);
    EXPECT_NE(page.find("<style>body { margin: 0 }</style>"), std::string::npos);
    EXPECT_NE(page.find("const closing = '<\\/script>'"), std::string::npos) << "the script cannot close itself";
    const nlohmann::json data = embedded(page);
    ASSERT_EQ(data["datasets"]["look"].size(), 2u);
    EXPECT_EQ(data["datasets"]["look"][1]["id"], "candidate_1");
    EXPECT_EQ(data["datasets"]["look"][1]["extras"]["quality"], 0.9);
    EXPECT_EQ(data["datasets"]["look"][0]["position"], nlohmann::json::parse("[0.1, 0, 0]"));
    EXPECT_EQ(data["scene"]["object_model"]["format"], "stl");
    EXPECT_EQ(data["scene"]["object_model"]["scale"], 0.001);
    EXPECT_EQ(data["object_model_base64"], "c29saWQgcGFydAplbmRzb2xpZCBwYXJ0Cg==");  // base64 of the STL's text
    EXPECT_EQ(data["scene"]["gripper"]["finger"]["length_m"], 0.05);
}

TEST_F(ViewerStep, DataThatLooksLikeMarkupCannotCloseTheScriptItSitsIn) {
    auto a = harness::make_candidate({0, 0, 0});
    a.extras.push_back({"", "note", YAML::Node("</script><script>alert(1)</script>")});
    const auto step = harness::make_instance(GRASP_PLUGIN_FILE, {{"output_file", "page.html"}}, options);
    ASSERT_EQ(harness::process(*step, {a}).status, GRASP_OK);
    const std::string page = read(folder.path() / "page.html");
    EXPECT_EQ(count(page, "</script>"), 2u) << "only the two scripts' own ends";
    EXPECT_EQ(embedded(page)["datasets"]["page"][0]["extras"]["note"], "</script><script>alert(1)</script>");
}

TEST_F(ViewerStep, MissingModelsAreRefusedAtConfigurationAndAnUnbuiltGuiWhenItRuns) {
    EXPECT_NE(harness::creation_refusal(GRASP_PLUGIN_FILE, {{"object_file_name", "/nonexistent/part.stl"}})
                  .find("no such file: /nonexistent/part.stl"),
              std::string::npos);
    fs::remove(web / "index.html");
    const auto step = harness::make_instance(GRASP_PLUGIN_FILE, {{"output_file", "page.html"}}, options);
    const auto result = harness::process(*step, {harness::make_candidate({0, 0, 0})});
    EXPECT_NE(result.status, GRASP_OK);
    EXPECT_NE(result.message.find("the web GUI is not built"), std::string::npos) << result.message;
    EXPECT_FALSE(fs::exists(folder.path() / "page.html")) << "nothing half-written";
}

// xdg-open was started with posix_spawnp and never waited for: each opened page left a zombie behind. It now goes
// through run_process, and a missing xdg-open is a warning, not a failure of the step.
TEST_F(ViewerStep, OpeningThePageRunsXdgOpenOnItAndLeavesNoChildBehind) {
    const fs::path bin = folder.path() / "bin";
    fs::create_directories(bin);
    std::ofstream(bin / "xdg-open") << "#!/bin/sh\necho \"$1\" > \"" << (folder.path() / "opened").string() << "\"\n";
    fs::permissions(bin / "xdg-open", fs::perms::owner_all);
    const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    setenv("PATH", (bin.string() + ":" + path).c_str(), 1);
    const auto step =
        harness::make_instance(GRASP_PLUGIN_FILE, {{"output_file", "page.html"}, {"open", true}}, options);
    const auto result = harness::process(*step, {harness::make_candidate({0, 0, 0})});
    setenv("PATH", path.c_str(), 1);
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    for (int i = 0; i < 200 && !fs::exists(folder.path() / "opened"); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_EQ(read(folder.path() / "opened"), (folder.path() / "page.html").string() + "\n");
    EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1) << "no child of this process is left to reap";
}

TEST_F(ViewerStep, TheThesisNamesAreTheSameStep) {
    for (const char* name : {"GRASPIT_VIEWER", "RVIZ_VIEWER"}) {
        const auto step = harness::make_named_instance(GRASP_PLUGIN_FILE, name, {{"output_file", "/dev/null/x"}});
        EXPECT_TRUE(step) << name;
    }
}

TEST_F(ViewerStep, GraspitViewerAlsoWritesAGraspitWorldPerCandidateWhenAsked) {
    auto a = harness::make_candidate({0.1, 0, 0});
    auto b = harness::make_candidate({0, 0.2, 0});
    b.id = "candidate_1";
    const fs::path worlds = folder.path() / "worlds";
    const auto step = harness::make_named_instance(
        GRASP_PLUGIN_FILE, "GRASPIT_VIEWER",
        {{"gripper_file_name", (harness::source_dir() / "configs/grippers/robotiq_2f_85.yaml").string()},
         {"object_file_name", (folder.path() / "part.stl").string()},
         {"output_file", (folder.path() / "look.html").string()},
         {"graspit_worlds", worlds.string()}});
    const auto result = harness::process(*step, {a, b});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_EQ(result.candidates.size(), 2u);
    EXPECT_TRUE(fs::exists(folder.path() / "look.html")) << "the page as VIEWER writes it";
    const std::string world = read(worlds / "candidate_0.xml");
    EXPECT_NE(world.find("<filename>Robotiq 2F-85</filename>"), std::string::npos) << world;
    EXPECT_NE(world.find("<filename>" + (folder.path() / "part.stl").string() + "</filename>"), std::string::npos);
    // The TCP 0.1 m along x, z up: the 2F-85's base 0.130 m below it, in millimetres.
    EXPECT_NE(world.find(")[100"), std::string::npos) << world;
    EXPECT_NE(world.find(" -130"), std::string::npos) << world;
    EXPECT_TRUE(fs::exists(worlds / "candidate_1.xml"));
}

}  // namespace
