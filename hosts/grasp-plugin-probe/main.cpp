// grasp-plugin-probe probe PATH        prints what the library holds, as JSON
// grasp-plugin-probe check NAME PATH   runs one conformance check, prints {"outcome", "detail"}
// Exit 0 when it could answer; a crash or hang is for the caller to see.
#include <grasp/conformance/checks.hpp>
#include <grasp/plugins/catalog.hpp>
#include <grasp/util/logging.hpp>
#include <grasp/util/json_text.hpp>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
    // Plugins' own log lines go to stderr; stdout carries only the answer.
    grasp::configure_logging(spdlog::level::warn);
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "probe" && argc == 3) {
        std::cout << grasp::json_text(grasp::plugins::to_json(grasp::plugins::probe_in_process(argv[2]))) << std::endl;
        return 0;
    }
    if (mode == "check" && argc == 4) {
        const grasp::conformance::CheckResult result = grasp::conformance::run_check(argv[2], argv[3]);
        const nlohmann::json answer{{"outcome", grasp::conformance::outcome_name(result.outcome)},
                                    {"detail", result.detail}};
        std::cout << grasp::json_text(answer) << std::endl;
        // Without exit handlers: LeakSanitizer's report at exit would pin a leaking plugin on whichever check
        // created an instance first; lifecycle.no_leak asks it itself.
        std::_Exit(0);
    }
    std::cerr << "usage: grasp-plugin-probe probe PATH | check NAME PATH\n";
    return 2;
}
