#include <grasp/plugins/catalog.hpp>
#include <grasp/util/json_text.hpp>

#include <grasp/util/installation.hpp>
#include <grasp/util/process.hpp>

#include <algorithm>
#include <cstdlib>
#include <future>
#include <optional>
#include <set>
#include <sstream>

namespace grasp::plugins {

namespace fs = std::filesystem;

std::vector<fs::path> plugin_search_dirs(const std::vector<fs::path>& config_dirs) {
    std::vector<fs::path> dirs{installation::builtin_plugin_dir()};
    for (const fs::path& dir : config_dirs) dirs.push_back(fs::absolute(dir));
    if (const char* env = std::getenv("GRASP_PLUGIN_PATH")) {
        std::stringstream list(env);
        for (std::string dir; std::getline(list, dir, ':');) {
            if (!dir.empty()) dirs.emplace_back(dir);
        }
    }
    return dirs;
}

namespace {

bool world_writable(const fs::path& path) {
    std::error_code error;
    const fs::perms perms = fs::status(path, error).permissions();
    return !error && (perms & fs::perms::others_write) != fs::perms::none;
}

// Why `location` (absolute) may not be searched, if it may not.
std::optional<std::string> unsafe(const fs::path& location, bool is_folder) {
    if (world_writable(location)) {
        return std::string(is_folder ? "the folder" : "the file") +
               " is world-writable: anyone could have put code there (chmod o-w " + location.string() + ")";
    }
    return std::nullopt;
}

}  // namespace

PluginFiles find_plugin_files(const std::vector<fs::path>& locations) {
    PluginFiles found;
    std::set<fs::path> seen;
    auto skip = [&](const fs::path& path, const std::string& why) {
        found.skipped.push_back({path, path.string() + ": not searched for plugins: " + why});
    };
    auto add = [&](const fs::path& file) {
        if (const auto why = unsafe(file, false)) return skip(file, *why);
        std::error_code error;
        const fs::path canonical = fs::weakly_canonical(file, error);
        if (seen.insert(error ? file : canonical).second) found.files.push_back(file);
    };
    for (const fs::path& location : locations) {
        std::error_code error;
        if (location.is_relative()) {
            skip(location, "a relative location would load code from wherever the command runs; give an absolute path");
            continue;
        }
        if (fs::is_symlink(location, error)) {
            found.notes.push_back(location.string() + " is a link to " +
                                  fs::weakly_canonical(location, error).string() + "; plugins are loaded from there");
        }
        if (fs::is_directory(location, error)) {
            if (const auto why = unsafe(location, true)) {
                skip(location, *why);
                continue;
            }
            std::vector<fs::path> in_dir;
            for (const auto& entry : fs::directory_iterator(location, error)) {
                if (entry.is_regular_file(error) && entry.path().extension() == ".so") in_dir.push_back(entry.path());
            }
            std::sort(in_dir.begin(), in_dir.end());
            std::for_each(in_dir.begin(), in_dir.end(), add);
        } else if (fs::exists(location, error)) {
            add(location);
        } else {
            skip(location, "no such file or folder");
        }
    }
    return found;
}

PluginDescription describe(const grasp_plugin_descriptor& d, const PluginLibrary& library) {
    auto text = [](const char* s) { return std::string(s ? s : ""); };
    return {text(d.id),
            text(d.name),
            text(d.vendor),
            text(d.version),
            text(d.description),
            text(d.license),
            text(d.url),
            grasp_kind_name(d.kind),
            d.flags,
            text(d.config_schema),
            format_version(library.abi_version()),
            library.path()};
}

nlohmann::json to_json(const PluginDescription& d) {
    return {{"id", d.id},           {"name", d.name},
            {"version", d.version}, {"kind", d.kind},
            {"abi", d.abi},         {"path", d.path.string()},
            {"vendor", d.vendor},   {"description", d.description},
            {"license", d.license}, {"url", d.url},
            {"flags", d.flags},     {"config_schema", d.config_schema}};
}

PluginDescription description_from_json(const nlohmann::json& j) {
    return {j.at("id"),          j.at("name"),          j.at("vendor"), j.at("version"),
            j.at("description"), j.at("license"),       j.at("url"),    j.at("kind"),
            j.at("flags"),       j.at("config_schema"), j.at("abi"),    j.at("path").get<std::string>()};
}

nlohmann::json to_json(const ProbeReport& report) {
    nlohmann::json plugins = nlohmann::json::array();
    for (const PluginDescription& d : report.plugins) plugins.push_back(to_json(d));
    nlohmann::json json{{"path", report.path.string()}, {"plugins", plugins}};
    if (report.error) json["error"] = *report.error;
    return json;
}

ProbeReport probe_in_process(const fs::path& path) {
    ProbeReport report{path, std::nullopt, {}};
    try {
        const auto library = PluginLibrary::open(path);
        for (const grasp_plugin_descriptor* d : library->descriptors())
            report.plugins.push_back(describe(*d, *library));
        if (report.plugins.empty()) report.error = path.string() + ": the library holds no plugin";
    } catch (const std::exception& e) {
        report.error = e.what();
    }
    return report;
}

ProbeReport probe_in_child(const fs::path& path, std::chrono::duration<double> timeout, const fs::path& helper) {
    ProbeReport report{path, std::nullopt, {}};
    const ProcessResult result = run_process({helper.string(), "probe", path.string()}, {timeout, {}});
    if (!result.succeeded()) {
        std::string detail = result.standard_error.substr(0, result.standard_error.find('\n'));
        report.error = path.string() + ": probe " + result.describe_end() + (detail.empty() ? "" : ": " + detail);
        return report;
    }
    try {
        std::string why;
        const std::optional<nlohmann::json> parsed = parse_json(result.standard_output, &why);
        if (!parsed) throw std::runtime_error(why);
        const nlohmann::json& json = *parsed;
        if (json.contains("error")) report.error = json["error"].get<std::string>();
        for (const nlohmann::json& plugin : json.at("plugins")) report.plugins.push_back(description_from_json(plugin));
    } catch (const std::exception& e) {
        report.error = path.string() + ": the probe's answer is unreadable: " + e.what();
    }
    return report;
}

Catalog Catalog::scan(const std::vector<fs::path>& files, std::chrono::duration<double> timeout,
                      const fs::path& helper) {
    constexpr std::size_t parallel_probes = 4;
    std::vector<ProbeReport> reports(files.size());
    for (std::size_t start = 0; start < files.size(); start += parallel_probes) {
        std::vector<std::future<ProbeReport>> running;
        for (std::size_t i = start; i < std::min(files.size(), start + parallel_probes); ++i) {
            running.push_back(std::async(std::launch::async, probe_in_child, files[i], timeout, helper));
        }
        for (std::size_t i = 0; i < running.size(); ++i) reports[start + i] = running[i].get();
    }
    Catalog catalog;
    std::set<std::string> ids;
    for (ProbeReport& report : reports) {
        if (report.error) {
            catalog.errors_.push_back({report.path, *report.error});
            continue;
        }
        for (PluginDescription& plugin : report.plugins) {
            if (!ids.insert(plugin.id).second) {
                catalog.errors_.push_back({report.path, report.path.string() + ": plugin id '" + plugin.id +
                                                            "' is already provided by an earlier library; ignored"});
                continue;
            }
            catalog.plugins_.push_back(std::move(plugin));
        }
    }
    return catalog;
}

Catalog Catalog::scan(const PluginFiles& found, std::chrono::duration<double> timeout, const fs::path& helper) {
    Catalog catalog = scan(found.files, timeout, helper);
    catalog.errors_.insert(catalog.errors_.begin(), found.skipped.begin(), found.skipped.end());
    catalog.notes_ = found.notes;
    return catalog;
}

Catalog Catalog::discover(const std::vector<fs::path>& config_dirs, std::chrono::duration<double> timeout) {
    return scan(find_plugin_files(plugin_search_dirs(config_dirs)), timeout, installation::probe_helper());
}

const PluginDescription* Catalog::find(const std::string& id_or_name, const std::string& kind) const {
    for (const bool by_id : {true, false}) {
        for (const PluginDescription& plugin : plugins_) {
            if ((by_id ? plugin.id : plugin.name) == id_or_name && (kind.empty() || plugin.kind == kind))
                return &plugin;
        }
    }
    return nullptr;
}

}  // namespace grasp::plugins
