// grasp demo: the launcher users know for grasp-demo (hosts/grasp-demo), which runs the whole mimic-grasping story
// with simulated hardware. The demo is a program of its own so that the product CLI links neither the daemon nor
// the tool's stand-ins; this subcommand replaces itself with it, passing its options on.
#include "commands.hpp"

#include <grasp/util/installation.hpp>

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace grasp::cli {

void add_demo_command(CLI::App& app, Globals& globals) {
    auto* command = app.add_subcommand("demo",
                                       "teach grasps with a simulated handler tool and tracker, post-process "
                                       "them and select one over HTTP; no hardware needed");
    auto keep = std::make_shared<std::string>();
    auto twin = std::make_shared<bool>(false);
    auto serve = std::make_shared<bool>(false);
    command->add_option("--keep", *keep, "leave every file the demo makes in this folder");
    command->add_flag("--twin", *twin, "use the tool's software twin even when the firmware and simavr are there");
    command->add_flag("--serve", *serve, "keep graspd and its web GUI up after the demo, until Ctrl-C");
    command->callback([keep, twin, serve, &globals] {
        const std::string program = installation::helper_program("grasp-demo").string();
        std::vector<std::string> arguments{program};
        if (!keep->empty()) arguments.insert(arguments.end(), {"--keep", *keep});
        if (*twin) arguments.push_back("--twin");
        if (*serve) arguments.push_back("--serve");
        std::vector<char*> argv;
        for (std::string& a : arguments) argv.push_back(a.data());
        argv.push_back(nullptr);
        std::fflush(stdout);
        ::execv(program.c_str(), argv.data());
        std::fprintf(stderr, "grasp demo: cannot run %s: %s\n", program.c_str(), std::strerror(errno));
        globals.exit_code = 1;
    });
}

}  // namespace grasp::cli
