#include <grasp/daemon/config.hpp>

#include <algorithm>
#include <limits>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/section.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/registry.hpp>
#include <grasp/util/file_text.hpp>
#include <grasp/util/installation.hpp>

#include <boost/asio/ip/address.hpp>

namespace grasp::daemon {

namespace {

using config::Section;

// What graspd writes (its output folder, the export): beside the file when relative.
std::filesystem::path output_path(const Section& s, const std::string& text) {
    if (text.empty()) return {};
    const std::filesystem::path p(text);
    return p.is_absolute() ? p : s.file().parent_path() / p;
}

// What graspd reads but need not exist yet (a data folder): resolved as every configuration file resolves a path.
std::filesystem::path input_path(const Section& s, const std::string& text) {
    return text.empty() ? std::filesystem::path() : installation::beside_or_shipped(s.file(), text);
}

// The folders selections read datasets from.
std::vector<std::filesystem::path> folders(Section& s, const std::string& key) {
    std::vector<std::filesystem::path> out;
    for (const auto& [at, item] : s.items(key, "folders")) {
        if (!item.IsScalar() || item.Scalar().empty()) {
            s.error(item, at, "expected a folder's path");
            continue;
        }
        out.push_back(input_path(s, item.Scalar()));
    }
    return out;
}

LocaliserConfig read_localiser(Section& localisation, const std::string& role, double default_window,
                               const plugins::Catalog& catalog) {
    LocaliserConfig c;
    c.role = role;
    localisation.require(role);
    Section s = localisation.section(role);
    if (!s.valid()) return c;
    s.require("plugin_name");
    const YAML::Node name_node = s.node()["plugin_name"];
    const std::string name = s.text("plugin_name");
    const YAML::Node config_node = s.node()["plugin_config_file"];
    const std::string config_text = s.text("plugin_config_file");
    c.executor_cmd = s.text("executor_cmd");
    c.terminator_cmd = s.text("terminator_cmd");
    c.ready_timeout_s = s.number("ready_timeout_s", 10.0, 0.1, 600.0, "from 0.1 to 600 s");
    c.acquisition_window_s = s.number("acquisition_window_s", default_window, 0.0, 60.0, "from 0 to 60 s");
    c.timeout_s = s.number("timeout_s", 5.0, 0.1, 600.0, "from 0.1 to 600 s");
    s.finish(
        "plugin_name, plugin_config_file, executor_cmd, terminator_cmd, ready_timeout_s, acquisition_window_s, "
        "timeout_s");
    if (name.empty()) return c;
    const plugins::PluginDescription* plugin = catalog.find(name, "localisation");
    if (plugin == nullptr) {
        std::string names;
        for (const auto& p : catalog.plugins()) {
            if (p.kind == "localisation") names += (names.empty() ? "" : ", ") + p.name;
        }
        s.error(
            name_node, "plugin_name",
            "no localisation plugin named '" + name + "' (available: " + (names.empty() ? "none found" : names) + ")");
        return c;
    }
    c.plugin = *plugin;
    YAML::Node plugin_yaml(YAML::NodeType::Map);
    std::filesystem::path plugin_file = s.file();
    if (!config_text.empty()) {
        plugin_file = input_path(s, config_text);
        c.plugin_config_file = plugin_file;
        try {
            plugin_yaml = config::load_yaml_file(plugin_file);
        } catch (const InputError& e) {
            s.error(config_node, "plugin_config_file", e.what());
            return c;
        }
        if (plugin_yaml.IsNull()) plugin_yaml = YAML::Node(YAML::NodeType::Map);
    }
    c.config_dir = plugin_file.parent_path();
    try {
        c.plugin_config =
            config::checked_plugin_config(plugin_yaml, plugin_file, "", nlohmann::json::parse(plugin->config_schema));
    } catch (const InputError& e) {
        s.diagnostics().insert(s.diagnostics().end(), e.diagnostics().begin(), e.diagnostics().end());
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
void check_against_registry(Section& tool, const ToolConfig& c) {
    if (!tool.valid()) return;
    dataset::Registry registry;
    try {
        registry = dataset::Registry::load(installation::configs_dir() / "registry.yaml");
    } catch (const InputError& e) {
        tool.error(tool.node(), "gripper_type", std::string("cannot check it: ") + e.what());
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
        tool.error(tool.node()[name], name, d.message);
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
    const YAML::Node root_node = config::load_yaml_file(file);
    std::vector<Diagnostic> diagnostics;
    Section root(root_node, "", file, diagnostics);
    DaemonConfig c;
    c.file = file;
    if (!root.valid()) {
        root.error(root_node, "", "a graspd configuration is a map (tool, localisation, teaching, selection, api)");
        config::throw_in_file_order(diagnostics);
    }

    root.require("tool");
    Section tool = root.section("tool");
    tool.require("device");
    c.tool.device = tool.text("device");
    const YAML::Node baud = tool.node()["baud"];
    c.tool.baud = static_cast<int>(tool.integer("baud", 115200, 1200, 2000000, " baud"));
    if (c.tool.baud != 115200) tool.error(baud, "baud", "the handler tool speaks 115200 baud only");
    // Which gripper types there are is the registry's to say (check_against_registry), not this reader's.
    c.tool.gripper_type = static_cast<int>(tool.integer("gripper_type", 1, 0, std::numeric_limits<int>::max()));
    c.tool.gripper_parameters = tool.numbers("gripper_parameters");
    c.tool.dofs = tool.numbers("dofs");
    c.tool.hold_ms = static_cast<int>(tool.integer("hold_ms", 0, 0, 60000, " ms"));
    tool.finish("device, baud, gripper_type, gripper_parameters, dofs, hold_ms");
    if (!has_errors(diagnostics)) check_against_registry(tool, c.tool);  // a layout for a type that is valid

    root.require("localisation");
    Section localisation = root.section("localisation");
    if (localisation.valid()) {
        c.tool_localiser = read_localiser(localisation, "tool", 3.0, catalog);
        c.object_localiser = read_localiser(localisation, "object", 0.0, catalog);
        localisation.finish("tool, object");
    }

    root.require("teaching");
    Section teaching = root.section("teaching");
    teaching.require("output_dir");
    const YAML::Node output_dir = teaching.node()["output_dir"];
    c.output_dir = output_path(teaching, teaching.text("output_dir"));
    if (output_dir && output_dir.IsScalar() && c.output_dir.empty()) {
        teaching.error(output_dir, "output_dir", "empty: name the folder that keeps the journal");
    }
    c.dataset_file = output_path(teaching, teaching.text("dataset_file"));
    if (c.dataset_file.empty() && !c.output_dir.empty()) c.dataset_file = c.output_dir / "dataset.yaml";
    c.object_model = input_path(teaching, teaching.text("object_model"));
    teaching.finish("output_dir, dataset_file, object_model");

    c.data_dirs = {c.file.parent_path()};
    Section selection = root.section("selection");
    if (selection.valid()) {
        if (selection.node()["data_dirs"]) c.data_dirs = folders(selection, "data_dirs");
        c.max_pending_requests = static_cast<std::size_t>(selection.integer("max_pending_requests", 16, 1, 10000));
        for (const char* kind : {"cascades", "datasets"}) {
            Section entries = selection.section(kind);
            if (!entries.valid()) continue;
            for (const auto& [name, value] : entries.entries()) {
                const std::filesystem::path path = entries.path(name, true);
                if (!path.empty()) (std::string(kind) == "cascades" ? c.cascades : c.datasets)[name] = path;
            }
            entries.finish("a name for each file");
        }
    }
    selection.finish("cascades, datasets, data_dirs, max_pending_requests");

    c.gui.object_model = c.object_model;
    Section gui = root.section("gui");
    if (gui.valid()) {
        if (gui.node()["object_model"]) c.gui.object_model = gui.path("object_model", false);
        c.gui.object_scale = gui.number("object_scale", 1.0, 1e-6, 1e6, "from 1e-6 to 1e6");
        c.gui.gripper = gui.path("gripper", false);
        c.gui.robot = gui.path("robot", false);
        c.gui.gripper_urdf = gui.path("gripper_urdf", false);
        const YAML::Node tcp_node = gui.node()["gripper_urdf_tcp"];
        if (tcp_node) {
            const std::vector<double> tcp = gui.numbers("gripper_urdf_tcp");
            if (tcp.size() != 7) {
                gui.error(tcp_node, "gripper_urdf_tcp", "expected [x, y, z, qx, qy, qz, qw]");
            } else {
                std::copy(tcp.begin(), tcp.end(), c.gui.gripper_urdf_tcp.begin());
            }
        }
    }
    gui.finish("object_model, object_scale, gripper, robot, gripper_urdf, gripper_urdf_tcp");
    c.gui.registry = registry_for_the_gui();

    Section api = root.section("api");
    const YAML::Node address = api.node()["address"];
    c.listen_address = api.text("address", "127.0.0.1");
    c.port = static_cast<unsigned short>(api.integer("port", 8080, 0, 65535));
    c.token = api.text("token");
    api.finish("address, port, token");
    root.finish("tool, localisation, teaching, selection, api, gui");
    boost::system::error_code bad;
    boost::asio::ip::make_address(c.listen_address, bad);
    if (bad) {
        api.error(address ? address : root_node, "address", "not an IP address: '" + c.listen_address + "'");
    } else if (!is_loopback(c.listen_address) && c.token.empty()) {
        api.error(address, "address",
                  "listening on " + c.listen_address +
                      " needs api/token: the API moves a robot, so only this machine may use it without one");
    }
    config::throw_in_file_order(diagnostics);
    return c;
}

}  // namespace grasp::daemon
