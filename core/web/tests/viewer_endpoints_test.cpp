// What the GUI reads to draw: the scene's files (only those configured), datasets as JSON with their extras and an
// evaluation's verdicts, and refusals that name what is missing.
#include <grasp/config/gripper_description.hpp>
#include <grasp/dataset/candidate_json.hpp>
#include <grasp/web/viewer_endpoints.hpp>
#include <grasp/web/viewer_page.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <unistd.h>

namespace {

using grasp::web::ViewerEndpoints;
using nlohmann::json;
namespace fs = std::filesystem;

grasp::dataset::Registry shipped_registry() {
    return grasp::dataset::Registry::load(grasp::harness::source_dir() / "configs" / "registry.yaml");
}

grasp::web::ViewerScene scene(fs::path model, double scale, fs::path gripper) {
    grasp::web::ViewerScene s;
    s.registry = shipped_registry();
    s.object_model = std::move(model);
    s.object_scale = scale;
    s.gripper = std::move(gripper);
    return s;
}

class Viewer : public ::testing::Test {
protected:
    void SetUp() override {
        fs::create_directories(dir);
        write("part.stl", "solid part\nendsolid part\n");
        write("gripper.yaml",
              "name: jaws\ngripper_type: 1\nfinger: {length_m: 0.05, width_m: 0.02, thickness_m: 0.01}\n");
        write(
            "set.yaml",
            "candidate_0:\n  method: {type: 3}\n  gripper: {type: 1, parameters: [1, 2, 3, 0.04, 5, 3], DOFs: [0.2]}\n"
            "  parent_frame_id: \"\"\n  position: {x: 0.1, y: 0, z: 0.2}\n"
            "  orientation: {x: 0, y: 1, z: 0, w: 0}\n  synthesis: {quality: 0.7, note: edge}\n"
            "candidate_4:\n  method: {type: 0}\n  gripper: {type: 1, parameters: [1, 2, 3, 0.05, 5, 3]}\n"
            "  position: {x: 0, y: 0, z: 0.1}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n");
        write("report.json", R"({"datasets": [{"candidates": [{"id": "candidate_4", "trials": 4, "successes": 3,
                                   "outcomes": {"SUCCESS": 3, "SLIPPED_ON_LIFT": 1}}]}]})");
        datasets["set"] = grasp::selection::PreparedDataset::load(dir / "set.yaml");
    }
    void TearDown() override { fs::remove_all(dir); }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }

    fs::path dir = fs::temp_directory_path() / ("grasp-viewer-" + std::to_string(::getpid()));
    grasp::web::NamedDatasets datasets;
};

TEST_F(Viewer, TheSceneNamesTheConfiguredFilesAndServesOnlyThem) {
    const ViewerEndpoints viewer(scene(dir / "part.stl", 0.001, dir / "gripper.yaml"));
    const auto scene = viewer.answer("GET", "/scene", datasets);
    ASSERT_TRUE(scene);
    EXPECT_EQ(scene->body["object_model"]["format"], "stl");
    EXPECT_EQ(scene->body["object_model"]["scale"], 0.001);
    EXPECT_EQ(scene->body["gripper"]["finger"]["length_m"], 0.05);
    EXPECT_TRUE(scene->body["robot"].is_null());
    const auto model = viewer.answer("GET", "/scene/object_model", datasets);
    EXPECT_EQ(*model->raw_body, "solid part\nendsolid part\n");
    EXPECT_EQ(viewer.answer("GET", "/scene/object_model", datasets)->raw_body, model->raw_body)
        << "every answer of one file shares one copy";
    write("part.stl", "solid part\n  facet normal 0 0 1\nendsolid part\n");
    EXPECT_EQ(*viewer.answer("GET", "/scene/object_model", datasets)->raw_body,
              "solid part\n  facet normal 0 0 1\nendsolid part\n")
        << "a file changed since is read again";
    EXPECT_EQ(*model->raw_body, "solid part\nendsolid part\n") << "and an answer in flight keeps what it had";
    EXPECT_EQ(model->content_type, "application/octet-stream");
    EXPECT_EQ(viewer.answer("GET", "/scene/robot", datasets)->status, 404u);
    EXPECT_FALSE(viewer.answer("GET", "/scene/../../etc/passwd", datasets)) << "no endpoint: the host's 404";
    EXPECT_FALSE(viewer.answer("POST", "/scene", datasets)) << "the host's route table answers 405";
    EXPECT_FALSE(viewer.answer("GET", "/status", datasets)) << "not the viewer's to answer";
    EXPECT_FALSE(viewer.answer("POST", "/datasets", datasets)) << "graspd's pre-load";
}

// A URDF's meshes come from its package (the folder above the URDF's), and from nowhere else.
TEST_F(Viewer, TheGrippersUrdfAndItsPackagesFilesAreServedAndNothingOutsideIt) {
    fs::create_directories(dir / "pkg" / "urdf");
    fs::create_directories(dir / "pkg" / "meshes");
    write("pkg/urdf/jaws.urdf", "<robot name='jaws'/>");
    write("pkg/meshes/finger.stl", "solid finger\n");
    write("secret.txt", "not for the GUI");
    fs::create_symlink(dir / "secret.txt", dir / "pkg" / "meshes" / "link.stl");
    grasp::web::ViewerScene s;
    s.gripper_urdf = dir / "pkg" / "urdf" / "jaws.urdf";
    s.gripper_urdf_tcp = {0, 0, 0.2, 0, 0, 0.7071067811865476, 0.7071067811865476};
    s.registry = shipped_registry();
    const ViewerEndpoints viewer(s);
    const auto described = viewer.answer("GET", "/scene", datasets)->body;
    EXPECT_EQ(described["gripper_urdf"]["package_url"], "/scene/gripper_package/");
    EXPECT_EQ(described["gripper_urdf"]["tcp"]["position"], json::parse("[0, 0, 0.2]"));
    EXPECT_EQ(described["dof_joints"], json::parse(R"({"1": ["finger_joint"]})"));
    EXPECT_EQ(*viewer.answer("GET", "/scene/gripper_urdf", datasets)->raw_body, "<robot name='jaws'/>");
    EXPECT_EQ(*viewer.answer("GET", "/scene/gripper_package/meshes/finger.stl", datasets)->raw_body, "solid finger\n");
    for (const char* outside :
         {"/scene/gripper_package/../secret.txt", "/scene/gripper_package/meshes/link.stl",
          "/scene/gripper_package//etc/passwd", "/scene/gripper_package/meshes/none.stl", "/scene/gripper_package/"}) {
        EXPECT_EQ(viewer.answer("GET", outside, datasets)->status, 404u) << outside;
    }
}

// The GUI draws what physics simulates and reads parameters by name: GET /scene carries the description with its
// defaults applied, the boxes of sdk::boxes_of (physics' geoms, core/physics/tests/jaw_model_test.cpp), a drawing for
// each gripper type and each type's layout.
TEST_F(Viewer, TheSceneCarriesTheBoxesPhysicsCollidesAndTheRegistrysLayouts) {
    const fs::path description = grasp::harness::source_dir() / "configs" / "grippers" / "robotiq_2f_85.yaml";
    const ViewerEndpoints viewer(scene({}, 1.0, description));
    const json body = viewer.answer("GET", "/scene", datasets)->body;
    const auto jaw = std::get<grasp::sdk::ParallelJaw>(grasp::config::read_gripper_description(description));
    const json& drawn = body["grippers"]["1"];
    ASSERT_EQ(drawn["boxes"].size(), grasp::sdk::boxes_of(jaw).size());
    for (const grasp::sdk::GripperBox& box : grasp::sdk::boxes_of(jaw)) {
        const auto same = std::find_if(drawn["boxes"].begin(), drawn["boxes"].end(),
                                       [&](const json& b) { return b["part"] == box.part; });
        ASSERT_NE(same, drawn["boxes"].end()) << box.part;
        EXPECT_EQ((*same)["size"], json(box.size)) << box.part;
        EXPECT_EQ((*same)["centre"], json(box.centre)) << box.part;
        EXPECT_EQ((*same)["opens"], box.opens) << box.part;
    }
    const json& palm =
        *std::find_if(drawn["boxes"].begin(), drawn["boxes"].end(), [](const json& b) { return b["part"] == "palm"; });
    EXPECT_EQ(palm["size"], json::parse("[0.085, 0.075, 0.02]")) << "depth along y, the palm's height along z";
    EXPECT_EQ(body["gripper"]["palm"]["height_m"], 0.02) << "the default, applied where the description is read";
    EXPECT_EQ(body["grippers"]["2"]["gripper_type"], 2) << "the other jaw type drawn with the SDK's defaults";
    EXPECT_EQ(body["grippers"]["3"]["kind"], "suction_cup");
    EXPECT_EQ(body["layouts"]["2"], json::parse(R"(["pre_grasp_width", "grasp_width", "release_width"])"));
    EXPECT_EQ(body["layouts"]["1"][3], "grasp_width");
}

// `grasp view --evaluation deep.json` ended in SIGSEGV: the report is refused at the parser, naming the file.
TEST_F(Viewer, AReportNestedDeeperThanAnyReportIsRefusedByName) {
    write("deep.json", "{\"datasets\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
    try {
        grasp::web::load_evaluation_report(dir / "deep.json");
        FAIL() << "accepted";
    } catch (const grasp::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nested deeper than 64 levels"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("deep.json"), std::string::npos) << e.what();
    }
}

// The GUI encodes a dataset's name in the path; a name with a space, an umlaut, '#' or '%' was a 404.
TEST_F(Viewer, ADatasetsNameIsPercentDecodedOnceAndANulIsRefused) {
    for (const char* name : {"my grasps", "b\xC3\xBCgel", "a#b", "100%"}) datasets[name] = datasets["set"];
    const ViewerEndpoints viewer({});
    for (const auto& [path, name] : {std::pair{"/datasets/my%20grasps", "my grasps"},
                                     {"/datasets/b%C3%BCgel", "b\xC3\xBCgel"},
                                     {"/datasets/a%23b", "a#b"},
                                     {"/datasets/100%25", "100%"}}) {
        const auto answer = viewer.answer("GET", path, datasets);
        ASSERT_EQ(answer->status, 200u) << path;
        EXPECT_EQ(answer->body["name"], name);
    }
    EXPECT_EQ(viewer.answer("GET", "/datasets/100%2525", datasets)->status, 404u) << "decoded once, not twice";
    EXPECT_EQ(viewer.answer("GET", "/datasets/set%00", datasets)->status, 400u);
    EXPECT_EQ(viewer.answer("GET", "/datasets/set%4", datasets)->status, 400u);
}

TEST_F(Viewer, ADatasetComesAsJsonWithItsExtrasAndItsEvaluation) {
    const ViewerEndpoints viewer({}, grasp::web::load_evaluation_report(dir / "report.json"));
    const auto list = viewer.answer("GET", "/datasets", datasets);
    EXPECT_EQ(list->body["datasets"], json::parse(R"([{"name": "set", "candidates": 2}])"));
    const auto set = viewer.answer("GET", "/datasets/set", datasets);
    ASSERT_EQ(set->status, 200u);
    const json& first = set->body["candidates"][0];
    EXPECT_EQ(first["id"], "candidate_0");
    EXPECT_EQ(first["method"], 3);
    EXPECT_EQ(first["position"], json::parse("[0.1, 0, 0.2]"));
    EXPECT_EQ(first["orientation"], json::parse("[0, 1, 0, 0]"));
    EXPECT_EQ(first["dofs"], json::parse("[0.2]"));
    EXPECT_EQ(first["extras"]["synthesis"], json::parse(R"({"quality": 0.7, "note": "edge"})"));
    EXPECT_FALSE(first.contains("evaluation"));
    const json& second = set->body["candidates"][1];
    EXPECT_EQ(second["id"], "candidate_4");
    EXPECT_EQ(second["evaluation"]["successes"], 3);
    EXPECT_EQ(viewer.answer("GET", "/datasets/other", datasets)->status, 404u);
}

TEST_F(Viewer, BadInputIsRefusedNamingTheFile) {
    write("broken.json", "{\"datasets\": 3}");
    try {
        grasp::web::load_evaluation_report(dir / "broken.json");
        FAIL() << "accepted a report without datasets";
    } catch (const grasp::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ViewerEndpoints(scene(dir / "missing.stl", 1.0, {})), grasp::InputError);
    write("list.yaml", "[1, 2]\n");
    EXPECT_THROW(ViewerEndpoints(scene({}, 1.0, dir / "list.yaml")), grasp::InputError);
}

// The page a VIEWER step writes holds what the endpoints answer: GET /scene (its model embedded instead of fetched)
// and GET /datasets/NAME's candidates, so a page and a served GUI draw the same thing.
TEST_F(Viewer, TheViewerPageHoldsWhatTheEndpointsAnswer) {
    const fs::path web = dir / "web";
    fs::create_directories(web);
    std::ofstream(web / "index.html") << "<html><head><link rel=\"stylesheet\" href=\"app.css\">\n"
                                         "<script type=\"module\" src=\"app.js\"></script></head><body></body></html>";
    std::ofstream(web / "app.css") << "body { margin: 0 }";
    std::ofstream(web / "app.js") << "console.log('</script>');";
    const grasp::web::ViewerScene s = scene(dir / "part.stl", 0.001, dir / "gripper.yaml");
    const auto& candidates = datasets["set"]->candidates();
    grasp::web::write_viewer_page(dir / "page.html", web, s, "set", candidates.size(),
                                  [&](std::size_t i) { return grasp::dataset::to_json(candidates[i]); });
    std::ifstream in(dir / "page.html");
    std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string open = "<script type=\"application/json\" id=\"grasp-embedded\">";
    const auto begin = page.find(open) + open.size();
    std::string text = page.substr(begin, page.find("</script>", begin) - begin);
    for (std::size_t at = 0; (at = text.find("<\\/", at)) != std::string::npos;) text.replace(at, 3, "</");
    const json embedded = json::parse(text);

    const ViewerEndpoints viewer(s);
    json served_scene = viewer.answer("GET", "/scene", datasets)->body;
    served_scene["object_model"]["url"] = "embedded:object_model";
    EXPECT_EQ(embedded["scene"], served_scene);
    EXPECT_EQ(embedded["object_model_base64"], "c29saWQgcGFydAplbmRzb2xpZCBwYXJ0Cg==");  // part.stl's text
    EXPECT_EQ(embedded["datasets"]["set"], viewer.answer("GET", "/datasets/set", datasets)->body["candidates"]);
    EXPECT_EQ(page.find("src=\"app.js\""), std::string::npos) << "nothing is fetched";
    EXPECT_NE(page.find("<style>body { margin: 0 }</style>"), std::string::npos);
    EXPECT_NE(page.find("console.log('<\\/script>')"), std::string::npos) << "the script cannot close itself";
}

// A plugin sees candidates through the C ABI; their JSON is the dataset's, field for field.
TEST_F(Viewer, ACandidateSeenThroughTheAbiHasTheSameJson) {
    const grasp::dataset::Candidate& c = datasets["set"]->candidates().front();
    grasp_candidate view{};
    view.struct_size = sizeof(grasp_candidate);
    view.id = c.id.c_str();
    view.method_type = c.method_type;
    view.gripper_type = c.gripper_type;
    view.parent_frame_id = c.parent_frame_id.c_str();
    view.pose = grasp::geometry::to_abi(c.pose);
    view.gripper_parameters = c.gripper_parameters.data();
    view.gripper_parameter_count = c.gripper_parameters.size();
    view.dofs = c.dofs.data();
    view.dof_count = c.dofs.size();
    const std::string extras = grasp::dataset::extras_json(c.extras).dump();
    view.extra_json = extras.c_str();
    EXPECT_EQ(grasp::dataset::to_json(view, 0), grasp::dataset::to_json(c));
    grasp::dataset::Candidate rated = c;
    rated.extras.push_back({"", "quality", YAML::Load("0.25")});
    const std::string rated_extras = grasp::dataset::extras_json(rated.extras).dump();
    view.extra_json = rated_extras.c_str();
    EXPECT_EQ(grasp::dataset::to_json(view, 0), grasp::dataset::to_json(rated));
    EXPECT_EQ(grasp::dataset::to_json(rated)["quality"], 0.25) << "quality_of, in the JSON";
}

}  // namespace
