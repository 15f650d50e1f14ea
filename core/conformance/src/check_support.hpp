// What the conformance checks share: how a check fails or does not apply, seeded synthetic inputs, loading and
// creating plugins, and the checks of each scope (library_checks.cpp, descriptor_checks.cpp, lifecycle_checks.cpp,
// config_checks.cpp, kind_checks.cpp), which checks.cpp lists in one table. Private to core/conformance/src.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/plugins/instance.hpp>

#include <grasp/util/temporary_folder.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace grasp::conformance::detail {

namespace fs = std::filesystem;
using json = nlohmann::json;
using plugins::PluginInstance;
using plugins::PluginLibrary;

// A failed expectation: the check stops with this reason.
struct Failure {
    std::string reason;
};

inline void expect(bool condition, const std::string& reason) {
    if (!condition) throw Failure{reason};
}

// The check does not apply to this library (a skip, not a failure).
struct NotApplicable {
    std::string reason;
};

// Synthetic inputs, seeded so a failure reproduces.
std::vector<dataset::Candidate> random_candidates(std::size_t count, uint32_t seed);

struct Cube {
    std::vector<float> vertices;
    std::vector<uint32_t> triangles;
    grasp_mesh_view view() const {
        return {vertices.data(),   vertices.size() / 3, 3 * sizeof(float), triangles.data(), triangles.size() / 3, "",
                "conformance-cube"};
    }
};

// A 5 cm cube centred on the object origin, outward-facing triangles.
Cube cube_mesh();

// A scoring context over a random cloud, the cube as the object model and two named frames.
struct Scene {
    std::vector<float> points;
    grasp_point_cloud_view cloud{};
    Cube model = cube_mesh();
    grasp_mesh_view model_view{};
    std::vector<grasp_named_pose> frames;
    grasp_scoring_context context{};

    Scene();
    Scene(const Scene&) = delete;  // the context points into the object
    Scene& operator=(const Scene&) = delete;
};

struct Loaded {
    std::shared_ptr<PluginLibrary> library;
    std::vector<const grasp_plugin_descriptor*> descriptors;
};

// Opens the library; a Failure when its factory lists no plugin.
Loaded load(const fs::path& path);
json default_config(const grasp_plugin_descriptor& d);
// Where the plugins of the running check resolve relative paths: a folder of its own, so that a step that writes a
// file (VIEWER's page) writes nothing into the caller's folder. A check in a child process uses the folder its
// runner made and names in `scratch_variable`, which the runner removes even when the child crashed or hung; a check
// run in process makes one, removed after it.
constexpr const char* scratch_variable = "GRASP_CONFORMANCE_SCRATCH";
class ScratchFolder {
public:
    ScratchFolder();
    ~ScratchFolder();
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    // The running check's folder (the system's temporary folder outside a check).
    static fs::path current();

private:
    std::optional<TemporaryFolder> own_;
};

plugins::HostOptions scratch_options();

// An instance made with the schema's defaults; a Failure naming the plugin when it cannot be made.
std::unique_ptr<PluginInstance> create_default(const Loaded& loaded, const grasp_plugin_descriptor& d,
                                               plugins::HostOptions options = scratch_options());

// The factory's create called directly, bypassing the host's checks.
struct RawCreate {
    grasp_status status = GRASP_OK;
    grasp_plugin* plugin = nullptr;
    std::string message;
};
RawCreate raw_create(const Loaded& loaded, const char* id, const char* config_json, const grasp_host* host);

std::string plugin_label(const grasp_plugin_descriptor& d);

// The checks. Each returns what it saw when the plugin passes, throws Failure when it does not and NotApplicable
// when the check does not apply.
std::string library_loads(const fs::path& path);
std::string library_exports_only_entry(const fs::path& path);
std::string entry_symbol(const fs::path& path);
std::string entry_version(const fs::path& path);
std::string entry_factory(const fs::path& path);
std::string descriptor_fields(const fs::path& path);
std::string descriptor_unique_ids(const fs::path& path);
std::string descriptor_config_schema(const fs::path& path);
std::string lifecycle_create_destroy(const fs::path& path);
std::string lifecycle_unknown_id(const fs::path& path);
std::string lifecycle_no_leak(const fs::path& path);
std::string config_refuses_malformed(const fs::path& path);
std::string config_fuzz(const fs::path& path);
std::string kind_contract(const fs::path& path);
std::string kind_robustness(const fs::path& path);
std::string kind_thread_safety(const fs::path& path);

}  // namespace grasp::conformance::detail
