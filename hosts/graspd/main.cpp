// graspd: the host daemon (docs/api.md). Teaches grasps with the handler tool and serves selections to robots.
#include <grasp/daemon/daemon.hpp>
#include <grasp/plugins/catalog.hpp>
#include <grasp/util/diagnostic.hpp>
#include <grasp/util/logging.hpp>

#include <grasp/cli/checks.hpp>
#include <spdlog/spdlog.h>

int main(int argc, char** argv) {
    CLI::App app{"graspd: mimic-grasping sessions with the handler tool, and the selection service (docs/api.md)"};
    std::string config_file, log_level = "info";
    std::vector<std::string> plugin_dirs;
    app.add_option("--config", config_file, "the daemon's YAML configuration")->required()->check(CLI::ExistingFile);
    app.add_option("--plugin-dir", plugin_dirs, "more folders to find plugins in");
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();
    if (const auto stop = grasp::cli::parse_command_line(app, argc, argv)) return *stop;
    try {
        grasp::configure_logging(grasp::parse_log_level(log_level));
        std::vector<std::filesystem::path> dirs(plugin_dirs.begin(), plugin_dirs.end());
        auto catalog = grasp::plugins::Catalog::discover(dirs);
        for (const auto& e : catalog.errors()) spdlog::warn("plugin {} skipped: {}", e.path.string(), e.error);
        for (const auto& note : catalog.notes()) spdlog::info("plugins: {}", note);
        auto config = grasp::daemon::load_daemon_config(config_file, catalog);
        grasp::daemon::Daemon daemon(std::move(config), std::move(catalog));
        return daemon.run();
    } catch (const grasp::InputError& e) {
        for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.to_string().c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "graspd: %s\n", e.what());
        return 1;
    }
}
