#include <grasp/synthesis/synthesis_job.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/section.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/plugins/candidate_views.hpp>
#include <grasp/plugins/instance.hpp>
#include <grasp/scene/scene_files.hpp>
#include <grasp/util/atomic_file.hpp>
#include <grasp/util/installation.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

namespace grasp::synthesis {

namespace fs = std::filesystem;

// Ten million candidates: about 5 GB of YAML and several of memory, far beyond any cell's use.
constexpr long long max_candidates_limit = 10'000'000;
constexpr double max_mesh_scale = 1000.0;  // a model unit of a kilometre: beyond that a part is no part
constexpr double min_mesh_scale = 1e-6;    // a micrometre: below it a part's area is lost in rounding

std::optional<std::string> input_named_by(const Job& job, const fs::path& output) {
    if (is_same_file(output, job.file)) return "job file";
    if (!job.mesh.empty() && is_same_file(output, job.mesh)) return "object model (mesh)";
    return std::nullopt;
}

namespace {

class JobReader {
public:
    JobReader(fs::path file, const plugins::Catalog& catalog) : file_(std::move(file)), catalog_(catalog) {}

    Job read() {
        const YAML::Node root = config::load_yaml_file(file_);
        Job job;
        job.file = file_;
        if (!root.IsMap()) {
            throw InputError(
                {{Severity::error, config::location_of(root, file_), "", "expected a map (plugin, mesh, ...)"}});
        }
        config::Section top(root, "", file_, diagnostics_);
        read_plugin(top, job);
        job.mesh = top.path("mesh", true);
        job.mesh_scale = top.number("mesh_scale", 1.0, min_mesh_scale, max_mesh_scale,
                                    "from 0.000001 to 1000 (model units to metres: 0.001 for millimetres)");
        if (const fs::path gripper = top.path("gripper", false); !gripper.empty()) {
            try {
                job.gripper = config::yaml_to_json(config::load_yaml_file(gripper), gripper).json;
            } catch (const InputError& e) {
                diagnostics_.insert(diagnostics_.end(), e.diagnostics().begin(), e.diagnostics().end());
            }
        }
        job.max_candidates = static_cast<uint64_t>(
            top.integer("max_candidates", 1000, 1, max_candidates_limit,
                        " (every candidate is held in memory and written as YAML, about 0.5 KB each)"));
        job.min_quality = top.number("min_quality", 0.0, -std::numeric_limits<double>::max(),
                                     std::numeric_limits<double>::max(), "finite");
        job.seed = static_cast<uint64_t>(top.integer("seed", 1, 0));
        const YAML::Node output = top.node()["output"];
        const std::string named = top.text("output");
        job.output = named.empty() ? file_.parent_path() / (file_.stem().string() + ".dataset.yaml")
                                   : installation::beside_or_shipped(file_, named);
        if (const auto input = input_named_by(job, job.output)) {
            top.error(output, "output", "is the " + *input + ": writing it would overwrite it");
        }
        top.finish("plugin, config, mesh, mesh_scale, gripper, max_candidates, min_quality, seed, output");
        config::throw_in_file_order(diagnostics_);
        return job;
    }

private:
    void read_plugin(config::Section& top, Job& job) {
        const YAML::Node name = top.take("plugin");
        const YAML::Node config = top.take("config");
        if (!name || !name.IsScalar()) {
            top.error(name, "plugin", "expected the name of a synthesis plugin (grasp plugins list)");
            return;
        }
        const plugins::PluginDescription* found = catalog_.find(name.Scalar(), "synthesis");
        if (!found) {
            top.error(name, "plugin", "no synthesis plugin is called '" + name.Scalar() + "' (grasp plugins list)");
            return;
        }
        job.plugin = *found;
        try {
            job.config = config::checked_plugin_config(config ? config : YAML::Node(YAML::NodeType::Map), file_,
                                                       "config", nlohmann::json::parse(found->config_schema));
        } catch (const InputError& e) {
            diagnostics_.insert(diagnostics_.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
    }

    fs::path file_;
    const plugins::Catalog& catalog_;
    std::vector<Diagnostic> diagnostics_;
};

// The CPU time of every thread of the process: a plugin may synthesise on several.
double process_cpu_seconds() {
    timespec now{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace

Job load_job(const fs::path& file, const plugins::Catalog& catalog) {
    return JobReader(fs::absolute(file).lexically_normal(), catalog).read();
}

Run run_job(const Job& job, std::function<void(double, std::string_view)> on_progress,
            std::shared_ptr<std::atomic<bool>> cancelled) {
    const scene::Mesh mesh = scene::read_mesh(job.mesh, job.mesh_scale);
    plugins::HostOptions options;
    options.config_dir = job.file.parent_path();
    options.cancelled = std::move(cancelled);
    options.on_progress = std::move(on_progress);
    plugins::PluginInstance instance(plugins::PluginLibrary::open(job.plugin.path), job.plugin.id, job.config, options);
    const auto& interface = instance.interface<grasp_synthesis_interface>(GRASP_SYNTHESIS_INTERFACE_ID);
    const grasp_mesh_view view = mesh.view();
    const std::string gripper = job.gripper.dump();
    const grasp_synthesis_request request{
        sizeof(grasp_synthesis_request), 0, &view, gripper.c_str(), job.seed, job.max_candidates, job.min_quality};
    plugins::CandidateCollector collector(nullptr, nullptr, false);
    std::array<char, 2048> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    const grasp_status status = interface.synthesize(instance.raw(), &request, collector.sink(), &message);
    Run run;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.cpu_seconds = process_cpu_seconds() - cpu_start;
    if ((status != GRASP_OK && status != GRASP_ERROR_CANCELLED) || !collector.first_error().empty()) {
        const std::string why = text[0] ? std::string(text.data()) : collector.first_error();
        throw plugins::PluginError(job.plugin.name + " (" + job.plugin.path.string() +
                                   "): " + grasp_status_name(status) + (why.empty() ? "" : ": " + why));
    }
    run.cancelled = status == GRASP_ERROR_CANCELLED;
    run.dataset.candidates = std::move(collector.candidates());
    for (std::size_t i = 0; i < run.dataset.candidates.size(); ++i) {
        dataset::Candidate& c = run.dataset.candidates[i];
        c.id = dataset::candidate_id(i);
        for (const dataset::ExtraKey& extra : c.extras) {
            double quality = 0.0;
            if (extra.section.empty() && extra.key == "quality" && extra.value.IsScalar() &&
                config::parse_double(extra.value.Scalar(), true, quality)) {
                run.qualities.push_back(quality);
            }
        }
    }
    return run;
}

}  // namespace grasp::synthesis
