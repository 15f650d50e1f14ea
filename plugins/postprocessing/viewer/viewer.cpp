// VIEWER (thesis §4.1.4.5, Snippets 4.9 and 4.10): writes a self-contained viewer page (the web GUI's dataset viewer
// with the dataset at this point of the pipeline, the object's model and the gripper's description inlined) and opens
// it when asked. Candidates pass through unchanged. GRASPIT_VIEWER and RVIZ_VIEWER take the thesis' keys and do the
// same, so pipelines written for GraspIt! or RViz run here without either.
#include <grasp/dataset/candidate_json.hpp>
#include <grasp/geometry/pose.hpp>
#include <grasp/interop/formats.hpp>
#include <grasp/sdk/plugin.hpp>
#include <grasp/util/installation.hpp>
#include <grasp/util/process.hpp>
#include <grasp/web/viewer_page.hpp>
#include <grasp/web/web_assets.hpp>

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The keys of every viewer step; GRASPIT_VIEWER adds graspit_worlds. Schemas are joined at compile time, since a
// plugin's metadata holds its schema as a constant.
constexpr char viewer_keys[] = R"keys(
    "path": {
      "type": "object",
      "properties": {
        "gripper_models_file_path": {"type": "string", "default": "", "description": "folder of gripper_file_name"},
        "object_models_file_path": {"type": "string", "default": "", "description": "folder of object_file_name"}
      },
      "additionalProperties": false
    },
    "gripper_file_name": {"type": "string", "default": "",
      "description": "a gripper description (configs/grippers) to draw; a GraspIt! XML or URDF is accepted and the grippers are then drawn from the candidates' parameters"},
    "object_file_name": {"type": "string", "default": "", "description": "the object's model: STL, PLY or OBJ"},
    "object_scale": {"type": "number", "default": 1, "exclusiveMinimum": 0, "description": "model units to metres"},
    "output_file": {"type": "string", "default": "viewer.html", "description": "the page, relative to the pipeline file"},
    "open": {"type": "boolean", "default": false, "description": "open the page with xdg-open once written"}
)keys";
constexpr char graspit_keys[] = R"keys(,
    "graspit_worlds": {"type": "string", "default": "",
      "description": "a folder to write a GraspIt! world per candidate into, as grasp convert --to graspit does (relative to the pipeline file)"}
)keys";
constexpr char schema_head[] = R"({"type": "object", "additionalProperties": false, "properties": {)";
constexpr char schema_tail[] = "}}";

template <std::size_t... Sizes>
constexpr auto joined(const char (&... parts)[Sizes]) {
    std::array<char, (Sizes + ...) - sizeof...(Sizes) + 1> out{};
    std::size_t at = 0;
    for (const std::string_view part : {std::string_view(parts, Sizes - 1)...}) {
        for (const char c : part) out[at++] = c;
    }
    return out;
}

constexpr auto viewer_schema = joined(schema_head, viewer_keys, schema_tail);
constexpr auto graspit_viewer_schema = joined(schema_head, viewer_keys, graspit_keys, schema_tail);
constexpr const char* schema = viewer_schema.data();
constexpr const char* graspit_schema = graspit_viewer_schema.data();

class Viewer : public grasp::sdk::PostprocessingPlugin {
public:
    static constexpr auto metadata = grasp::sdk::Metadata()
                                         .id("org.adaptive-grasp.postprocessing.viewer")
                                         .name("VIEWER")
                                         .vendor("Adaptive Grasp Planner")
                                         .version("1.0.0")
                                         .description(
                                             "Writes a self-contained viewer page of the dataset at this point of the "
                                             "pipeline, with the object's model and the gripper drawn at each "
                                             "candidate; candidates pass through unchanged.")
                                         .license("Apache-2.0")
                                         .flags(GRASP_FLAG_DETERMINISTIC)
                                         .config_schema(schema);

    Viewer(const grasp::sdk::Host& host, const json& settings) : host_(host) {
        const grasp::sdk::Config config(settings);
        const json folders = settings.value("path", json::object());
        if (!folders.is_object()) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "path: expected a map of the two models' folders");
        }
        const auto in = [&](const char* folder, const std::string& name) -> fs::path {
            if (name.empty()) return {};
            const std::string dir = folders.value(folder, "");
            return host_.resolve_path(dir.empty() ? name : (fs::path(dir) / name).string());
        };
        gripper_file_ = in("gripper_models_file_path", config.get<std::string>("gripper_file_name", ""));
        object_file_ = in("object_models_file_path", config.get<std::string>("object_file_name", ""));
        object_scale_ = config.get<double>("object_scale", 1.0);
        output_ = host_.resolve_path(config.get<std::string>("output_file", "viewer.html"));
        open_ = config.get<bool>("open", false);
        for (const fs::path* file : {&gripper_file_, &object_file_}) {
            if (!file->empty() && !fs::is_regular_file(*file)) {
                throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "no such file: " + file->string());
            }
        }
    }

    void process(const grasp_dataset_view& input, const grasp::sdk::CandidateSink& output) override {
        const grasp::sdk::Candidates candidates(input.candidates);
        for (std::size_t i = 0; i < candidates.size(); ++i) output.emit(candidates[i], static_cast<int64_t>(i));
        grasp::web::ViewerScene scene;
        scene.object_model = object_file_;
        scene.object_scale = object_scale_;
        const std::string extension = gripper_file_.extension().string();
        if (extension == ".yaml" || extension == ".yml") scene.gripper = gripper_file_;
        // The shipped registry: a plugin does not see the host's --registry files.
        scene.registry = grasp::dataset::Registry::load(grasp::installation::configs_dir() / "registry.yaml");
        try {
            grasp::web::write_viewer_page(output_, grasp::web::web_dir(), scene, output_.stem().string(),
                                          candidates.size(),
                                          [&](std::size_t i) { return grasp::dataset::to_json(candidates[i], i); });
        } catch (const std::runtime_error& e) {
            throw grasp::sdk::Error(GRASP_ERROR_INTERNAL, e.what());
        }
        host_.info("viewer page of " + std::to_string(candidates.size()) + " candidates: " + output_.string());
        if (open_) open_page();
    }

private:
    // xdg-open may wait for the browser it starts, so it runs in the background, in a session of its own: run_process
    // ends the process group of what it ran, and the browser must outlive this step. `setsid -w` makes the session
    // before the shell that starts xdg-open runs, and waits for that shell, which ends at once; xdg-open is then the
    // init system's to reap, and nothing of this process is left as a zombie.
    void open_page() const {
        const std::string file = output_.string();
        const grasp::ProcessResult opened = grasp::run_process(
            {"/usr/bin/setsid", "-w", "/bin/sh", "-c",
             "command -v xdg-open >/dev/null || exit 127; xdg-open \"$1\" </dev/null >/dev/null 2>&1 &", "sh", file},
            {.timeout = std::chrono::seconds(10), .environment = {}});
        if (!opened.succeeded()) {
            host_.warn("could not run xdg-open (" + opened.describe_end() + "); open " + file + " in a browser");
        }
    }

protected:
    grasp::sdk::Host host_;
    fs::path gripper_file_, object_file_, output_;
    double object_scale_ = 1.0;
    bool open_ = false;
};

// The thesis' names for the same step (Snippets 4.9 and 4.10). GRASPIT_VIEWER also writes a GraspIt! world per
// candidate when asked, through grasp convert's writer, for those who do open GraspIt!.
class GraspItViewer final : public Viewer {
public:
    static constexpr auto metadata = Viewer::metadata.id("org.adaptive-grasp.postprocessing.graspit-viewer")
                                         .name("GRASPIT_VIEWER")
                                         .description(
                                             "Snippet 4.9's step: writes this project's viewer page (as VIEWER) "
                                             "and, with graspit_worlds, a GraspIt! world per candidate.")
                                         .config_schema(graspit_schema);

    GraspItViewer(const grasp::sdk::Host& host, const json& settings) : Viewer(host, settings) {
        const std::string worlds = grasp::sdk::Config(settings).get<std::string>("graspit_worlds", "");
        if (!worlds.empty()) worlds_ = host_.resolve_path(worlds);
    }

    void process(const grasp_dataset_view& input, const grasp::sdk::CandidateSink& output) override {
        Viewer::process(input, output);
        if (!worlds_.empty()) write_worlds(grasp::sdk::Candidates(input.candidates));
    }

private:
    void write_worlds(const grasp::sdk::Candidates& candidates) const {
        namespace interop = grasp::interop;
        grasp::dataset::Dataset dataset;
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            const grasp_candidate& view = candidates[i];
            grasp::dataset::Candidate c;
            c.id = view.id ? view.id : grasp::dataset::candidate_id(i);
            c.method_type = view.method_type;
            c.gripper_type = view.gripper_type;
            c.gripper_parameters.assign(view.gripper_parameters,
                                        view.gripper_parameters + view.gripper_parameter_count);
            c.dofs.assign(view.dofs, view.dofs + view.dof_count);
            c.parent_frame_id = view.parent_frame_id ? view.parent_frame_id : "";
            c.pose = grasp::geometry::from_abi(view.pose);
            dataset.candidates.push_back(std::move(c));
        }
        // The shipped registry: a plugin does not see the host's --registry files.
        const grasp::dataset::Registry registry =
            grasp::dataset::Registry::load(grasp::installation::configs_dir() / "registry.yaml");
        const std::string extension = gripper_file_.extension().string();
        interop::Conversion conversion{
            registry,
            extension == ".yaml" || extension == ".yml"
                ? interop::gripper_described_by(registry, gripper_file_)
                : interop::gripper_of_type(registry,
                                           dataset.candidates.empty() ? 0 : dataset.candidates[0].gripper_type),
            std::nullopt,
            {}};
        if (!object_file_.empty()) conversion.object = interop::ObjectModel{object_file_.string(), object_scale_};
        interop::write_grasps(worlds_, interop::Format::graspit, dataset, conversion);
        for (const grasp::Diagnostic& warning : conversion.warnings) host_.warn(warning.message);
        host_.info(std::to_string(candidates.size()) + " GraspIt! worlds: " + worlds_.string());
    }

    fs::path worlds_;
};

class RvizViewer final : public Viewer {
public:
    using Viewer::Viewer;
    static constexpr auto metadata = Viewer::metadata.id("org.adaptive-grasp.postprocessing.rviz-viewer")
                                         .name("RVIZ_VIEWER")
                                         .description(
                                             "Snippet 4.10's step: writes this project's viewer page (as VIEWER) "
                                             "instead of opening RViz.");
};

}  // namespace

GRASP_EXPORT_PLUGINS(Viewer, GraspItViewer, RvizViewer)
