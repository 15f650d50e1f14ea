// grasp plugins list | info, and grasp conformance
#include "commands.hpp"

#include <grasp/conformance/runner.hpp>
#include <grasp/plugins/catalog.hpp>
#include <grasp/util/atomic_file.hpp>
#include <grasp/util/installation.hpp>
#include <grasp/util/json_text.hpp>

#include <iomanip>
#include <iostream>

namespace grasp::cli {

namespace {

namespace fs = std::filesystem;

plugins::Catalog scan(const Globals& globals, double timeout_s) {
    return plugins::Catalog::discover(globals.plugin_dirs, std::chrono::duration<double>(timeout_s));
}

std::string flag_names(uint64_t flags) {
    std::string names;
    auto add = [&](uint64_t bit, const char* name) {
        if (flags & bit) names += (names.empty() ? "" : ", ") + std::string(name);
    };
    add(GRASP_FLAG_THREAD_SAFE, "thread-safe");
    add(GRASP_FLAG_DETERMINISTIC, "deterministic");
    add(GRASP_FLAG_EXPENSIVE, "expensive");
    add(GRASP_FLAG_LOADER, "loader");
    return names.empty() ? "none" : names;
}

void add_list(CLI::App& parent, Globals& globals) {
    auto* command = parent.add_subcommand("list", "list every plugin found, each library probed in a child process");
    auto json = std::make_shared<bool>(false);
    auto timeout = std::make_shared<double>(5.0);
    command->add_flag("--json", *json, "print the list as JSON");
    command->add_option("--timeout", *timeout, "seconds a library may take to answer its probe")
        ->capture_default_str()
        ->check(positive_number());
    command->callback([json, timeout, &globals] {
        const plugins::Catalog catalog = scan(globals, *timeout);
        if (*json) {
            nlohmann::json out{{"plugins", nlohmann::json::array()}, {"errors", nlohmann::json::array()}};
            for (const auto& plugin : catalog.plugins()) {
                nlohmann::json entry = plugins::to_json(plugin);
                entry.erase("config_schema");
                out["plugins"].push_back(entry);
            }
            for (const auto& error : catalog.errors())
                out["errors"].push_back({{"path", error.path.string()}, {"error", error.error}});
            out["notes"] = catalog.notes();
            std::cout << json_text(out, 2) << "\n";
        } else {
            std::cout << std::left << std::setw(16) << "KIND" << std::setw(20) << "NAME" << std::setw(10) << "VERSION"
                      << "ID\n";
            for (const auto& p : catalog.plugins()) {
                std::cout << std::setw(16) << p.kind << std::setw(20) << p.name << std::setw(10) << p.version << p.id
                          << "\n";
            }
            for (const auto& error : catalog.errors()) std::cerr << "error: " << error.error << "\n";
            for (const auto& note : catalog.notes()) std::cerr << "note: " << note << "\n";
        }
        globals.exit_code = 0;
    });
}

void add_info(CLI::App& parent, Globals& globals) {
    auto* command = parent.add_subcommand("info", "describe one plugin: metadata, flags and configuration schema");
    auto id = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    command->add_option("ID", *id, "plugin id, or the name configs use for it")->required();
    command->add_flag("--json", *json, "print the description as JSON");
    command->callback([id, json, &globals] {
        const plugins::Catalog catalog = scan(globals, 5.0);
        const plugins::PluginDescription* plugin = catalog.find(*id);
        if (plugin == nullptr) {
            std::cerr << "grasp: no plugin with id or name '" << *id << "'; 'grasp plugins list' shows them\n";
            globals.exit_code = 1;
            return;
        }
        const nlohmann::json schema = nlohmann::json::parse(plugin->config_schema, nullptr, false);
        if (*json) {
            nlohmann::json out = plugins::to_json(*plugin);
            out["config_schema"] = schema;
            std::cout << json_text(out, 2) << "\n";
        } else {
            std::cout << plugin->name << " " << plugin->version << " (" << plugin->kind << " plugin)\n"
                      << "  id:          " << plugin->id << "\n"
                      << "  description: " << plugin->description << "\n"
                      << "  vendor:      " << plugin->vendor << "\n"
                      << "  license:     " << plugin->license << "\n"
                      << "  url:         " << plugin->url << "\n"
                      << "  flags:       " << flag_names(plugin->flags) << "\n"
                      << "  ABI:         " << plugin->abi << "\n"
                      << "  library:     " << plugin->path.string() << "\n"
                      << "  configuration schema:\n"
                      << schema.dump(2) << "\n";
        }
        globals.exit_code = 0;
    });
}

void print_report(const conformance::PluginReport& report) {
    std::cout << report.path.string() << ": " << (report.passed() ? "PASSED" : "FAILED") << "\n";
    for (const conformance::CheckResult& check : report.checks) {
        std::string outcome = conformance::outcome_name(check.outcome);
        for (char& c : outcome) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        std::cout << "  " << std::left << std::setw(6) << outcome << std::setw(30) << check.name << check.detail
                  << "\n";
    }
}

void add_conformance(CLI::App& app, Globals& globals) {
    auto* command =
        app.add_subcommand("conformance", "check plugin libraries against the ABI and their kind's contract");
    auto files = std::make_shared<std::vector<fs::path>>();
    auto json = std::make_shared<bool>(false);
    auto junit = std::make_shared<fs::path>();
    auto in_process = std::make_shared<bool>(false);
    auto timeout = std::make_shared<double>(10.0);
    command->add_option("PLUGIN", *files, "plugin libraries (.so)")->required()->check(CLI::ExistingFile);
    command->add_flag("--json", *json, "print the results as JSON");
    command->add_option("--junit", *junit, "also write a JUnit XML report to this file");
    command->add_flag("--in-process", *in_process, "run the checks in this process (for a debugger; no protection)");
    command->add_option("--timeout", *timeout, "seconds each check may take")
        ->capture_default_str()
        ->check(positive_number());
    command->callback([=, &globals] {
        conformance::RunOptions options{*in_process, std::chrono::duration<double>(*timeout),
                                        installation::probe_helper()};
        std::vector<conformance::PluginReport> reports;
        for (const fs::path& file : *files) reports.push_back(conformance::run_suite(file, options));
        if (*json) {
            nlohmann::json out = nlohmann::json::array();
            for (const auto& report : reports) out.push_back(conformance::to_json(report));
            std::cout << json_text(reports.size() == 1 ? out[0] : out, 2) << "\n";
        } else {
            for (const auto& report : reports) print_report(report);
        }
        if (!junit->empty()) write_file_atomically(*junit, conformance::to_junit(reports));
        const bool all_passed = std::all_of(reports.begin(), reports.end(), [](const auto& r) { return r.passed(); });
        globals.exit_code = all_passed ? 0 : 1;
    });
}

}  // namespace

void add_plugin_commands(CLI::App& app, Globals& globals) {
    auto* plugins = app.add_subcommand("plugins", "the plugins this host can find");
    plugins->require_subcommand(1);
    add_list(*plugins, globals);
    add_info(*plugins, globals);
    add_conformance(app, globals);
}

}  // namespace grasp::cli
