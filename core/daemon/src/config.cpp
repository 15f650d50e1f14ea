#include <grasp/daemon/config.hpp>

#include <algorithm>
#include <cmath>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/registry.hpp>
#include <grasp/util/file_text.hpp>
#include <grasp/util/installation.hpp>

#include <boost/asio/ip/address.hpp>

namespace grasp::daemon {

namespace {

// Reads typed values out of one YAML file, collecting every error with its location and key.
class Reader {
public:
    explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

    void error(const YAML::Node& node, const std::string& key, const std::string& message) {
        diagnostics_.push_back({Severity::error, config::location_of(node, file_), key, message});
    }
    YAML::Node map(const YAML::Node& parent, const std::string& name, const std::string& key, bool required) {
        const YAML::Node node = parent[name];
        if (!node) {
            if (required) error(parent, key, "missing (a map is expected here)");
            return {};
        }
        if (!node.IsMap()) {
            error(node, key, "expected a map");
            return {};
        }
        return node;
    }
    std::string text(const YAML::Node& parent, const std::string& name, const std::string& key, bool required,
                     std::string fallback = "") {
        const YAML::Node node = parent ? parent[name] : YAML::Node();
        if (!node) {
            if (required) error(parent, key, "missing");
            return fallback;
        }
        if (!node.IsScalar()) {
            error(node, key, "expected a string");
            return fallback;
        }
        return node.Scalar();
    }
    double number(const YAML::Node& parent, const std::string& name, const std::string& key, double fallback,
                  double minimum, double maximum) {
        const YAML::Node node = parent ? parent[name] : YAML::Node();
        if (!node) return fallback;
        double value = 0;
        if (!config::parse_double(node, value)) {
            error(node, key, "expected a number");
        } else if (!(value >= minimum && value <= maximum)) {  // NaN is in no range
            error(node, key, "must be in [" + format(minimum) + ", " + format(maximum) + "]");
        } else {
            return value;
        }
        return fallback;
    }
    int integer(const YAML::Node& parent, const std::string& name, const std::string& key, int fallback, int minimum,
                int maximum) {
        const YAML::Node node = parent ? parent[name] : YAML::Node();
        if (!node) return fallback;
        long long value = 0;
        if (!config::parse_integer(node, value)) {
            error(node, key, "expected an integer");
        } else if (value < minimum || value > maximum) {
            error(node, key, "must be in " + std::to_string(minimum) + ".." + std::to_string(maximum));
        } else {
            return static_cast<int>(value);
        }
        return fallback;
    }
    std::vector<double> numbers(const YAML::Node& parent, const std::string& name, const std::string& key) {
        std::vector<double> out;
        const YAML::Node node = parent ? parent[name] : YAML::Node();
        if (!node) return out;
        if (!node.IsSequence()) {
            error(node, key, "expected a list of numbers");
            return out;
        }
        for (std::size_t i = 0; i < node.size(); ++i) {
            double value = 0;
            if (!config::parse_double(node[i], value)) {
                error(node[i], key + "/" + std::to_string(i), "expected a number");
            } else if (!std::isfinite(value)) {
                error(node[i], key + "/" + std::to_string(i), "expected a finite number, not " + node[i].Scalar());
            }
            out.push_back(value);
        }
        return out;
    }
    // A misspelt key is an error, not a default silently used instead.
    void only(const YAML::Node& node, const std::string& key, std::initializer_list<const char*> known) {
        if (!node || !node.IsMap()) return;
        for (const auto& entry : node) {
            const std::string name = entry.first.Scalar();
            if (std::find_if(known.begin(), known.end(), [&](const char* k) { return name == k; }) != known.end()) {
                continue;
            }
            std::string names;
            for (const char* k : known) names += (names.empty() ? "" : ", ") + std::string(k);
            error(entry.first, key.empty() ? name : key + "/" + name, "unknown key (known keys: " + names + ")");
        }
    }
    std::vector<std::filesystem::path> paths(const YAML::Node& parent, const std::string& name,
                                             const std::string& key) {
        std::vector<std::filesystem::path> out;
        const YAML::Node node = parent ? parent[name] : YAML::Node();
        if (!node) return out;
        if (!node.IsSequence()) {
            error(node, key, "expected a list of folders");
            return out;
        }
        for (std::size_t i = 0; i < node.size(); ++i) {
            if (!node[i].IsScalar() || node[i].Scalar().empty()) {
                error(node[i], key + "/" + std::to_string(i), "expected a folder's path");
                continue;
            }
            out.push_back(path(node[i].Scalar()));
        }
        return out;
    }
    // What graspd writes (its output folder, the export): beside the file when relative.
    std::filesystem::path output_path(const std::string& text) const {
        if (text.empty()) return {};
        const std::filesystem::path p(text);
        return p.is_absolute() ? p : file_.parent_path() / p;
    }
    // What graspd reads: the policy of every configuration file (config::Section::path): beside the file, else among
    // the shipped configs when only they have it, so `gripper: grippers/robotiq_2f_85.yaml` reads here as in an
    // evaluation or a synthesis job.
    std::filesystem::path path(const std::string& text) const {
        return text.empty() ? std::filesystem::path() : installation::beside_or_shipped(file_, text);
    }
    const std::filesystem::path& file() const { return file_; }
    std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

private:
    static std::string format(double v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    }
    std::filesystem::path file_;
    std::vector<Diagnostic> diagnostics_;
};

LocaliserConfig read_localiser(Reader& r, const YAML::Node& parent, const std::string& role, double default_window,
                               const plugins::Catalog& catalog) {
    LocaliserConfig c;
    c.role = role;
    const std::string key = "localisation/" + role;
    const YAML::Node node = r.map(parent, role, key, true);
    if (!node) return c;
    r.only(node, key,
           {"plugin_name", "plugin_config_file", "executor_cmd", "terminator_cmd", "ready_timeout_s",
            "acquisition_window_s", "timeout_s"});
    const std::string name = r.text(node, "plugin_name", key + "/plugin_name", true);
    c.executor_cmd = r.text(node, "executor_cmd", key + "/executor_cmd", false);
    c.terminator_cmd = r.text(node, "terminator_cmd", key + "/terminator_cmd", false);
    c.ready_timeout_s = r.number(node, "ready_timeout_s", key + "/ready_timeout_s", 10.0, 0.1, 600.0);
    c.acquisition_window_s =
        r.number(node, "acquisition_window_s", key + "/acquisition_window_s", default_window, 0.0, 60.0);
    c.timeout_s = r.number(node, "timeout_s", key + "/timeout_s", 5.0, 0.1, 600.0);
    if (name.empty()) return c;
    const plugins::PluginDescription* plugin = catalog.find(name, "localisation");
    if (plugin == nullptr) {
        std::string names;
        for (const auto& p : catalog.plugins()) {
            if (p.kind == "localisation") names += (names.empty() ? "" : ", ") + p.name;
        }
        r.error(
            node["plugin_name"], key + "/plugin_name",
            "no localisation plugin named '" + name + "' (available: " + (names.empty() ? "none found" : names) + ")");
        return c;
    }
    c.plugin = *plugin;
    const std::string config_text = r.text(node, "plugin_config_file", key + "/plugin_config_file", false);
    YAML::Node plugin_yaml(YAML::NodeType::Map);
    std::filesystem::path plugin_file = r.file();
    if (!config_text.empty()) {
        plugin_file = r.path(config_text);
        c.plugin_config_file = plugin_file;
        try {
            plugin_yaml = config::load_yaml_file(plugin_file);
        } catch (const InputError& e) {
            r.diagnostics().push_back({Severity::error, config::location_of(node["plugin_config_file"], r.file()),
                                       key + "/plugin_config_file", e.what()});
            return c;
        }
        if (plugin_yaml.IsNull()) plugin_yaml = YAML::Node(YAML::NodeType::Map);
    }
    c.config_dir = plugin_file.parent_path();
    try {
        c.plugin_config =
            config::checked_plugin_config(plugin_yaml, plugin_file, "", nlohmann::json::parse(plugin->config_schema));
    } catch (const InputError& e) {
        r.diagnostics().insert(r.diagnostics().end(), e.diagnostics().begin(), e.diagnostics().end());
    }
    return c;
}

// The gripper types' layouts and DOF joints, for the GUI; none when the registry cannot be read (the tool's check
// reports that).
dataset::Registry registry_for_the_gui() {
    try {
        return dataset::Registry::load(installation::configs_dir() / "registry.yaml");
    } catch (const InputError&) {
        return {};
    }
}

// Every taught candidate carries these: a layout the registry does not have makes datasets `validate` refuses.
void check_against_registry(Reader& r, const YAML::Node& tool, const ToolConfig& c) {
    if (!tool) return;
    dataset::Registry registry;
    try {
        registry = dataset::Registry::load(installation::configs_dir() / "registry.yaml");
    } catch (const InputError& e) {
        r.error(tool, "tool/gripper_type", std::string("cannot check it: ") + e.what());
        return;
    }
    dataset::Candidate taught;
    taught.id = "candidate_0";
    taught.method_type = c.method_type;
    taught.gripper_type = c.gripper_type;
    taught.gripper_parameters = c.gripper_parameters;
    for (const Diagnostic& d : dataset::validate_against_registry(dataset::Dataset{{taught}, {}}, registry)) {
        const bool about_parameters = d.key.find("gripper/parameters") != std::string::npos;
        const char* name = about_parameters ? "gripper_parameters" : "gripper_type";
        r.error(tool[name] ? tool[name] : tool, std::string("tool/") + name, d.message);
    }
}

bool is_loopback(const std::string& address) {
    boost::system::error_code error;
    const auto parsed = boost::asio::ip::make_address(address, error);
    return !error && parsed.is_loopback();
}

}  // namespace

DaemonConfig load_daemon_config(const std::filesystem::path& given, const plugins::Catalog& catalog) {
    const std::filesystem::path file = std::filesystem::absolute(given);  // its folder anchors every relative path
    const YAML::Node root = config::load_yaml_file(file);
    Reader r(file);
    DaemonConfig c;
    c.file = file;
    if (!root.IsMap()) {
        r.error(root, "", "a graspd configuration is a map (tool, localisation, teaching, selection, api)");
        throw InputError(r.diagnostics());
    }
    r.only(root, "", {"tool", "localisation", "teaching", "selection", "api", "gui"});
    const YAML::Node tool = r.map(root, "tool", "tool", true);
    r.only(tool, "tool", {"device", "baud", "gripper_type", "gripper_parameters", "dofs", "hold_ms"});
    c.tool.device = r.text(tool, "device", "tool/device", true);
    c.tool.baud = r.integer(tool, "baud", "tool/baud", 115200, 1200, 2000000);
    if (c.tool.baud != 115200) r.error(tool["baud"], "tool/baud", "the handler tool speaks 115200 baud only");
    c.tool.gripper_type = r.integer(tool, "gripper_type", "tool/gripper_type", 1, 1, 3);
    c.tool.gripper_parameters = r.numbers(tool, "gripper_parameters", "tool/gripper_parameters");
    c.tool.dofs = r.numbers(tool, "dofs", "tool/dofs");
    c.tool.hold_ms = r.integer(tool, "hold_ms", "tool/hold_ms", 0, 0, 60000);

    if (!has_errors(r.diagnostics())) check_against_registry(r, tool, c.tool);  // a layout for a type that is valid

    const YAML::Node localisation = r.map(root, "localisation", "localisation", true);
    r.only(localisation, "localisation", {"tool", "object"});
    if (localisation) {
        c.tool_localiser = read_localiser(r, localisation, "tool", 3.0, catalog);
        c.object_localiser = read_localiser(r, localisation, "object", 0.0, catalog);
    }

    const YAML::Node teaching = r.map(root, "teaching", "teaching", true);
    r.only(teaching, "teaching", {"output_dir", "dataset_file", "object_model"});
    c.output_dir = r.output_path(r.text(teaching, "output_dir", "teaching/output_dir", true));
    if (teaching && teaching["output_dir"] && c.output_dir.empty()) {
        r.error(teaching["output_dir"], "teaching/output_dir", "empty: name the folder that keeps the journal");
    }
    c.dataset_file = r.output_path(r.text(teaching, "dataset_file", "teaching/dataset_file", false));
    if (c.dataset_file.empty() && !c.output_dir.empty()) c.dataset_file = c.output_dir / "dataset.yaml";
    c.object_model = r.path(r.text(teaching, "object_model", "teaching/object_model", false));

    c.data_dirs = {c.file.parent_path()};
    if (const YAML::Node selection = r.map(root, "selection", "selection", false)) {
        r.only(selection, "selection", {"cascades", "datasets", "data_dirs", "max_pending_requests"});
        if (selection["data_dirs"]) c.data_dirs = r.paths(selection, "data_dirs", "selection/data_dirs");
        c.max_pending_requests = static_cast<std::size_t>(
            r.integer(selection, "max_pending_requests", "selection/max_pending_requests", 16, 1, 10000));
        for (const char* section : {"cascades", "datasets"}) {
            const YAML::Node entries = r.map(selection, section, std::string("selection/") + section, false);
            if (!entries) continue;
            for (const auto& entry : entries) {
                const std::string name = entry.first.Scalar();
                const std::string key = std::string("selection/") + section + "/" + name;
                if (!entry.second.IsScalar()) {
                    r.error(entry.second, key, "expected a file path");
                    continue;
                }
                const std::filesystem::path path = r.path(entry.second.Scalar());
                if (const auto why = not_a_regular_file(path)) r.error(entry.second, key, *why + ": " + path.string());
                (std::string(section) == "cascades" ? c.cascades : c.datasets)[name] = path;
            }
        }
    }

    c.gui.object_model = c.object_model;
    if (const YAML::Node gui = r.map(root, "gui", "gui", false)) {
        r.only(gui, "gui", {"object_model", "object_scale", "gripper", "robot", "gripper_urdf", "gripper_urdf_tcp"});
        const auto existing = [&](const char* name) {
            const std::filesystem::path path = r.path(r.text(gui, name, std::string("gui/") + name, false));
            if (const auto why = path.empty() ? std::nullopt : not_a_regular_file(path)) {
                r.error(gui[name], std::string("gui/") + name, *why + ": " + path.string());
            }
            return path;
        };
        if (gui["object_model"]) c.gui.object_model = existing("object_model");
        c.gui.object_scale = r.number(gui, "object_scale", "gui/object_scale", 1.0, 1e-6, 1e6);
        c.gui.gripper = existing("gripper");
        c.gui.robot = existing("robot");
        c.gui.gripper_urdf = existing("gripper_urdf");
        if (gui["gripper_urdf_tcp"]) {
            const std::vector<double> tcp = r.numbers(gui, "gripper_urdf_tcp", "gui/gripper_urdf_tcp");
            if (tcp.size() != 7) {
                r.error(gui["gripper_urdf_tcp"], "gui/gripper_urdf_tcp", "expected [x, y, z, qx, qy, qz, qw]");
            } else {
                std::copy(tcp.begin(), tcp.end(), c.gui.gripper_urdf_tcp.begin());
            }
        }
    }
    c.gui.registry = registry_for_the_gui();

    const YAML::Node api = r.map(root, "api", "api", false);
    r.only(api, "api", {"address", "port", "token"});
    c.listen_address = r.text(api, "address", "api/address", false, "127.0.0.1");
    c.port = static_cast<unsigned short>(r.integer(api, "port", "api/port", 8080, 0, 65535));
    c.token = r.text(api, "token", "api/token", false);
    boost::system::error_code bad;
    boost::asio::ip::make_address(c.listen_address, bad);
    if (bad) {
        r.error(api ? api["address"] : root, "api/address", "not an IP address: '" + c.listen_address + "'");
    } else if (!is_loopback(c.listen_address) && c.token.empty()) {
        r.error(api["address"], "api/address",
                "listening on " + c.listen_address +
                    " needs api/token: the API moves a robot, so only this machine "
                    "may use it without one");
    }
    if (has_errors(r.diagnostics())) throw InputError(r.diagnostics());
    return c;
}

}  // namespace grasp::daemon
