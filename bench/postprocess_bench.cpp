// postprocess_bench [--quick]: the post-processing pipeline on 10^5 and 10^6 candidates, and the distance filter
// against the O(N^2) reference in the same process. Figures: docs/performance.md.
//
// Data: "demonstrations" are clusters of 20 noisy copies (1.5 mm, 2 degrees) of random grasps, like taught
// datasets; "distinct" are uniform random poses, the worst case for the filter's output size.
#include <grasp/dataset/io.hpp>
#include <grasp/dataset/sample_candidates.hpp>
#include <grasp/geometry/pose.hpp>
#include <grasp/plugins/candidate_views.hpp>
#include <grasp/plugins/instance.hpp>
#include <grasp/postprocess/pipeline.hpp>
#include <grasp/util/huge_pages.hpp>
#include <grasp/util/installation.hpp>
#include <grasp/util/logging.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>

using namespace grasp;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
double peak_mib() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

std::vector<dataset::Candidate> make_candidates(std::size_t count, bool demonstrations, uint32_t seed) {
    dataset::CandidateSampling sampling;
    sampling.prototype.method_type = 2;
    sampling.prototype.gripper_type = 1;
    sampling.prototype.gripper_parameters = {100, 0.05, 0.024, 0.012, 0.024, 3};
    sampling.prototype.dofs = {0.012};
    sampling.low = Eigen::Vector3d::Constant(-0.15);
    sampling.high = Eigen::Vector3d::Constant(0.15);
    sampling.copies_per_grasp = demonstrations ? 20 : 1;
    return dataset::sample_candidates(count, seed, sampling);
}

const nlohmann::json filter_config{{"abs_euclidean_distance_threshold", 0.01},
                                   {"abs_roll_distance_threshold", 20},
                                   {"abs_pitch_distance_threshold", 20},
                                   {"abs_yaw_distance_threshold", 20}};

// The thesis' definition, as simply as it can be written: every candidate against every kept one.
std::size_t reference_filter(const std::vector<dataset::Candidate>& input) {
    struct Kept {
        Eigen::Vector3d position;
        geometry::ZyxAngles angles;
    };
    std::vector<Kept> kept;
    for (const dataset::Candidate& c : input) {
        const geometry::ZyxAngles a = geometry::to_zyx(c.pose.orientation);
        bool duplicate = false;
        for (const Kept& k : kept) {
            auto close = [](double x, double y) {
                return std::abs(geometry::wrap_degrees(geometry::radians_to_degrees(x - y))) < 20.0;
            };
            if ((c.pose.position - k.position).norm() < 0.01 && close(a.roll, k.angles.roll) &&
                close(a.pitch, k.angles.pitch) && close(a.yaw, k.angles.yaw)) {
                duplicate = true;
                break;
            }
        }
        if (!duplicate) kept.push_back({c.pose.position, a});
    }
    return kept.size();
}

struct FilterRun {
    std::size_t kept;
    double seconds;
};

FilterRun plugin_filter(const std::vector<dataset::Candidate>& input) {
    auto library =
        plugins::PluginLibrary::open(installation::builtin_plugin_dir() / "grasp_postprocessing_distance_filter.so");
    plugins::PluginInstance filter(library, library->descriptors().at(0)->id, filter_config);
    const auto start = Clock::now();
    const plugins::CandidateViews views(input);
    plugins::CandidateCollector collector(&input, &views);
    const grasp_dataset_view view{sizeof(grasp_dataset_view), 0, "bench", views.array()};
    if (filter.interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID)
            .process(filter.raw(), &view, collector.sink(), nullptr) != GRASP_OK) {
        throw std::runtime_error("the distance filter failed: " + collector.first_error());
    }
    return {collector.candidates().size(), seconds_since(start)};
}

void compare_filters(std::size_t sample, std::size_t full, bool demonstrations) {
    const auto input = make_candidates(sample, demonstrations, 7);
    const auto start = Clock::now();
    const std::size_t reference_kept = reference_filter(input);
    const double reference_s = seconds_since(start);
    const FilterRun fast = plugin_filter(input);
    const auto big = make_candidates(full, demonstrations, 8);
    const FilterRun fast_full = plugin_filter(big);
    // The reference costs N x kept comparisons; extrapolated with the kept fraction the full run measured.
    const double scale = (static_cast<double>(full) * static_cast<double>(fast_full.kept)) /
                         (static_cast<double>(sample) * static_cast<double>(reference_kept));
    std::printf(
        "distance filter, %-14s sample %7zu: reference %8.3f s, plugin %7.4f s, ratio %7.1fx, same result: %s\n",
        demonstrations ? "demonstrations" : "distinct", sample, reference_s, fast.seconds, reference_s / fast.seconds,
        fast.kept == reference_kept ? "yes" : "NO");
    std::printf(
        "distance filter, %-14s N = %7zu: plugin %7.3f s (kept %zu); "
        "reference extrapolated (N x kept) %9.1f s, ratio %8.0fx\n",
        demonstrations ? "demonstrations" : "distinct", full, fast_full.seconds, fast_full.kept, reference_s * scale,
        reference_s * scale / fast_full.seconds);
}

void end_to_end(const plugins::Catalog& catalog, std::size_t count, bool demonstrations) {
    const fs::path folder = fs::temp_directory_path() / ("grasp-bench-" + std::to_string(::getpid()));
    fs::create_directories(folder / "part");
    dataset::write_dataset(folder / "part" / "file_0.yaml", {make_candidates(count, demonstrations, 9), {}});
    std::ofstream(folder / "pipeline.yaml") << "output_file_path: out.yaml\nros_verbosity_level: warn\npipeline:\n"
                                               "  0_LOAD_CANDIDATES: {model_file_name: part}\n"
                                               "  1_DISTANCE_FILTER: {abs_euclidean_distance_threshold: 0.01}\n"
                                               "  2_TCP_ANGLE_TWIN: {Rz: 180}\n"
                                               "  3_OBJ_ANGLE_TWIN: {azimuth: 180}\n";
    const auto start = Clock::now();
    const auto pipeline = postprocess::load_pipeline(folder / "pipeline.yaml", catalog);
    std::vector<double> peaks;
    const auto result = postprocess::run_pipeline(
        pipeline, {false, [&](const postprocess::StepSummary&) { peaks.push_back(peak_mib()); }});
    const double total = seconds_since(start);
    double steps = 0;
    std::printf("pipeline, %-14s N = %7zu:", demonstrations ? "demonstrations" : "distinct", count);
    for (std::size_t i = 0; i < result.steps.size(); ++i) {
        std::printf(" %s %.3f s (peak %.0f MiB);", result.steps[i].method.c_str(), result.steps[i].seconds, peaks[i]);
        steps += result.steps[i].seconds;
    }
    std::printf(" conversions and write %.3f s; end to end %.3f s, %zu candidates out\n", total - steps, total,
                result.output.candidates.size());
    fs::remove_all(folder);
}

}  // namespace

int main(int argc, char** argv) {
    restart_with_huge_pages(argv);  // as `grasp` does
    const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
    configure_logging(spdlog::level::warn);
    const auto catalog = plugins::Catalog::scan(plugins::find_plugin_files({installation::builtin_plugin_dir()}),
                                                std::chrono::seconds(10), installation::probe_helper());
    // First, while the heap is as cold as in a user's `grasp postprocess` run; then again once it is warm.
    std::printf("cold process: ");
    end_to_end(catalog, 100000, true);
    compare_filters(quick ? 2000 : 20000, quick ? 100000 : 1000000, false);
    compare_filters(quick ? 2000 : 20000, quick ? 100000 : 1000000, true);
    for (const std::size_t count : {std::size_t{100000}, std::size_t{1000000}}) {
        if (quick && count > 100000) break;
        std::printf("warm heap: ");
        end_to_end(catalog, count, true);
    }
    std::printf("warm heap: ");
    end_to_end(catalog, 100000, false);
    return 0;
}
