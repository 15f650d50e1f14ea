// The configuration files users write: a post-processing pipeline, a selection cascade, a synthesis job,
// graspd.yaml, an evaluation file, a robot's trial log, a registry and a gripper description (the first byte picks
// which, the rest is the file). Each
// reader must end in a value or an InputError naming the file; any other exception is a finding (a raw yaml-cpp or json
// error reaching the user).
#include <grasp/config/gripper_description.hpp>
#include <grasp/daemon/config.hpp>
#include <grasp/dataset/registry.hpp>
#include <grasp/evaluation/evaluation_file.hpp>
#include <grasp/postprocess/pipeline.hpp>
#include <grasp/selection/selector.hpp>
#include <grasp/synthesis/synthesis_job.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "scratch_folder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const std::filesystem::path file = grasp::fuzz::scratch_folder() / "config.yaml";
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    static const grasp::plugins::Catalog no_plugins;
    try {
        // Grown from 4 to 8 as readers came, so that the corpus' first bytes keep their reader.
        switch (data[0] % 8) {
        case 0:
            grasp::postprocess::load_pipeline(file, no_plugins);
            break;
        case 1:
            grasp::selection::load_cascade(file, no_plugins);
            break;
        case 2:
            grasp::synthesis::load_job(file, no_plugins);
            break;
        case 4:
            grasp::evaluation::read_evaluation_file(file);
            break;
        case 5:
            grasp::evaluation::read_trial_log(file);
            break;
        case 6:
            grasp::dataset::Registry::load(file);
            break;
        case 7:
            grasp::config::read_gripper_description(file);
            break;
        default:
            grasp::daemon::load_daemon_config(file, no_plugins);
            break;
        }
    } catch (const grasp::InputError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
    return 0;
}
