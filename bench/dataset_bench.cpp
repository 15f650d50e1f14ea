// Reading datasets: the fast reader against yaml-cpp, both in this process on the same text (the reader alone), and
// both as the whole `grasp dataset validate` command on the same file (yaml-cpp made to read it by a leading %YAML
// directive, which the fast reader leaves to it); then the same command with and without transparent huge pages
// (GRASP_HUGE_PAGES=0). Each pair runs alternately in one invocation, so the ratios share the machine's noise, and
// each pair must read the same dataset. The figures are in docs/performance.md.
//   build/bin/dataset_bench [--quick]      (10^4 candidates with --quick, else 10^5)
#include <grasp/dataset/io.hpp>
#include <grasp/dataset/sample_candidates.hpp>
#include <grasp/util/installation.hpp>
#include <grasp/util/process.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace grasp;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

dataset::Dataset random_dataset(std::size_t count) {
    dataset::CandidateSampling sampling;
    sampling.prototype.method_type = 2;
    sampling.prototype.gripper_type = 1;
    sampling.prototype.gripper_parameters = {100, 0.05, 0.024, 0.012, 0.024, 3};
    sampling.prototype.dofs = {0.012};
    sampling.prototype.parent_frame_id = "object";
    sampling.low = Eigen::Vector3d::Constant(-0.15);
    sampling.high = Eigen::Vector3d::Constant(0.15);
    return {dataset::sample_candidates(count, 7, sampling), {}};
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

// Runs `a` and `b` alternately `rounds` times; their medians in seconds.
std::pair<double, double> alternate(int rounds, const std::function<void()>& a, const std::function<void()>& b) {
    std::vector<double> as, bs;
    for (int r = 0; r < rounds; ++r) {
        for (auto [run, times] : {std::pair{&a, &as}, std::pair{&b, &bs}}) {
            const auto start = Clock::now();
            (*run)();
            times->push_back(std::chrono::duration<double>(Clock::now() - start).count());
        }
    }
    return {median(as), median(bs)};
}

void validate(const fs::path& file, std::vector<std::pair<std::string, std::string>> environment = {}) {
    const ProcessResult run = run_process(
        {(installation::executable_path().parent_path() / "grasp").string(), "dataset", "validate", file.string()},
        {std::chrono::minutes(10), std::move(environment)});
    if (run.exit_code != 0) {
        std::fprintf(stderr, "grasp dataset validate %s failed: %s\n", file.c_str(), run.standard_error.c_str());
        std::exit(1);
    }
}

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
    const std::size_t count = quick ? 10000 : 100000;
    const int rounds = quick ? 3 : 5;
    const std::string text = dataset::format_dataset(random_dataset(count));
    const std::string through_yaml_cpp = "%YAML 1.2\n---\n" + text;

    dataset::ReadResult fast, reference;
    const auto [fast_s, yaml_cpp_s] = alternate(
        rounds, [&] { fast = dataset::read_dataset_text(text, "bench.yaml"); },
        [&] { reference = dataset::read_dataset_text_with_yaml_cpp(text, "bench.yaml"); });
    if (has_errors(fast.diagnostics) || has_errors(reference.diagnostics) ||
        dataset::format_dataset(fast.dataset) != dataset::format_dataset(reference.dataset)) {
        std::printf("the two readers read different datasets\n");
        return 1;
    }
    std::printf("reader alone, %zu candidates, %.1f MB in memory: fast %.3f s, yaml-cpp %.3f s; ratio %.1fx\n", count,
                static_cast<double>(text.size()) / 1e6, fast_s, yaml_cpp_s, yaml_cpp_s / fast_s);

    const fs::path folder = fs::temp_directory_path() / ("grasp-dataset-bench-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    const fs::path plain = folder / "plain.yaml", directive = folder / "yaml_cpp.yaml";
    std::ofstream(plain) << text;
    std::ofstream(directive) << through_yaml_cpp;
    if (dataset::format_dataset(dataset::load_dataset(directive)) != dataset::format_dataset(fast.dataset)) {
        std::printf("the %%YAML file reads as another dataset\n");
        return 1;
    }
    const auto [command_fast_s, command_yaml_cpp_s] = alternate(
        rounds, [&] { validate(plain); }, [&] { validate(directive); });
    std::printf(
        "grasp dataset validate, whole command: fast reader %.3f s, yaml-cpp %.3f s (same dataset, a %%YAML line "
        "ahead); ratio %.1fx\n",
        command_fast_s, command_yaml_cpp_s, command_yaml_cpp_s / command_fast_s);

    const auto [huge_s, small_s] = alternate(
        rounds, [&] { validate(plain); },
        [&] {
            validate(plain, {{"GRASP_HUGE_PAGES", "0"}});
        });
    std::printf(
        "grasp dataset validate, whole command: transparent huge pages %.3f s, 4 KiB pages (GRASP_HUGE_PAGES=0) "
        "%.3f s; ratio %.2fx\n",
        huge_s, small_s, small_s / huge_s);
    fs::remove_all(folder);
    return 0;
}
