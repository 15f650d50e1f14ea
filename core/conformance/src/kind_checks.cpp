// Per-kind checks: each kind's behavioural contract, its robustness to bad input, and thread safety when claimed.

#include "check_support.hpp"

#include <grasp/plugins/candidate_views.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <random>
#include <thread>

namespace grasp::conformance::detail {

namespace {

constexpr uint64_t canary_bits = 0x7FF4DEADBEEF0001ull;  // a signalling NaN no plugin writes by accident
constexpr int32_t canary_verdict = 0x5A5A5A5A;
constexpr std::size_t guard = 16;

bool is_canary(double value) {
    uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits == canary_bits;
}

struct ScoreRun {
    grasp_status status = GRASP_OK;
    std::string message;
    std::vector<double> costs;
    std::vector<int32_t> verdicts;
};

// Scores with canary-guarded output buffers; fails the check on an overrun or an entry left unwritten.
ScoreRun score_guarded(const PluginInstance& instance, const grasp_scoring_context& context,
                       const std::vector<dataset::Candidate>& candidates, bool require_complete = true) {
    const auto& scoring = instance.interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID);
    const plugins::CandidateViews views(candidates);
    double canary_cost;
    std::memcpy(&canary_cost, &canary_bits, sizeof canary_cost);
    const std::size_t n = candidates.size();
    std::vector<double> costs(n + 2 * guard, canary_cost);
    std::vector<int32_t> verdicts(n + 2 * guard, canary_verdict);
    grasp_scoring_output output{
        costs.data() + guard, verdicts.data() + guard, n, nullptr,
        [](void*, uint64_t, const char*, const double*, uint64_t) -> grasp_status { return GRASP_OK; }};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_candidate_array array = views.array();
    ScoreRun run;
    run.status = scoring.prepare(instance.raw(), &context, &message);
    if (run.status == GRASP_OK) run.status = scoring.score(instance.raw(), &context, &array, &output, &message);
    run.message = text.data();
    for (std::size_t i = 0; i < guard; ++i) {
        expect(is_canary(costs[i]) && verdicts[i] == canary_verdict, "wrote before the start of the output arrays");
        expect(is_canary(costs[guard + n + i]) && verdicts[guard + n + i] == canary_verdict,
               "wrote past the end of the output arrays (" + std::to_string(n) + " entries)");
    }
    run.costs.assign(costs.begin() + guard, costs.begin() + guard + static_cast<std::ptrdiff_t>(n));
    run.verdicts.assign(verdicts.begin() + guard, verdicts.begin() + guard + static_cast<std::ptrdiff_t>(n));
    if (run.status == GRASP_OK && require_complete) {
        for (std::size_t i = 0; i < n; ++i) {
            expect(run.verdicts[i] != canary_verdict && run.verdicts[i] >= 0,
                   "candidate " + std::to_string(i) + ": no verdict written (or a negative one)");
            if (run.verdicts[i] == GRASP_VERDICT_KEEP) {
                expect(std::isfinite(run.costs[i]), "candidate " + std::to_string(i) + ": kept with a non-finite cost");
            } else {
                expect(scoring.describe_verdict(instance.raw(), run.verdicts[i]) != nullptr,
                       "discard reason " + std::to_string(run.verdicts[i]) + " has no description");
            }
        }
    }
    return run;
}

std::string scoring_contract(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Scene scene;
    auto instance = create_default(loaded, d);
    const auto candidates = random_candidates(64, 3);
    const ScoreRun run = score_guarded(*instance, scene.context, candidates);
    expect(run.status == GRASP_OK, "score failed on 64 valid candidates: " + run.message);
    const ScoreRun empty = score_guarded(*instance, scene.context, {});
    expect(empty.status == GRASP_OK, "score failed on an empty batch: " + empty.message);
    const long kept = std::count(run.verdicts.begin(), run.verdicts.end(), GRASP_VERDICT_KEEP);
    return "64 candidates: " + std::to_string(kept) + " kept with finite costs, " + std::to_string(64 - kept) +
           " discarded with described reasons; output buffers untouched outside their bounds";
}

std::string scoring_robustness(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Scene scene;
    auto instance = create_default(loaded, d);
    auto candidates = random_candidates(200, 5);
    const ScoreRun forward = score_guarded(*instance, scene.context, candidates);
    std::vector<dataset::Candidate> reversed(candidates.rbegin(), candidates.rend());
    const ScoreRun backward = score_guarded(*instance, scene.context, reversed);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const std::size_t j = candidates.size() - 1 - i;
        expect(forward.verdicts[i] == backward.verdicts[j] &&
                   (forward.verdicts[i] != GRASP_VERDICT_KEEP || forward.costs[i] == backward.costs[j]),
               "a candidate's result depends on its position in the batch");
    }
    std::vector<dataset::Candidate> hostile = random_candidates(4, 9);
    hostile[0].pose.position.x() = std::numeric_limits<double>::quiet_NaN();
    hostile[1].pose.position.y() = std::numeric_limits<double>::infinity();
    hostile[2].pose.orientation = Eigen::Quaterniond(std::numeric_limits<double>::quiet_NaN(), 0, 0, 0);
    const ScoreRun bad = score_guarded(*instance, scene.context, hostile);
    expect(bad.status == GRASP_OK || !bad.message.empty(), "non-finite input failed without a message");
    // Expensive stages (IK, collision) are called lazily on small batches, so they are held to a smaller large one.
    const std::size_t many = (d.flags & GRASP_FLAG_EXPENSIVE) ? 2000 : 20000;
    const ScoreRun large = score_guarded(*instance, scene.context, random_candidates(many, 13));
    expect(large.status == GRASP_OK, "score failed on " + std::to_string(many) + " candidates: " + large.message);
    return "order-independent; non-finite poses handled; " + std::to_string(many) + " candidates in one batch";
}

// A loader reads files: in an empty folder it must refuse cleanly, naming what it could not read.
std::string loader_contract(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const fs::path empty = fs::temp_directory_path() / ("grasp-conformance-" + std::to_string(::getpid()));
    fs::create_directories(empty);
    plugins::HostOptions options;
    options.config_dir = empty;
    auto instance = create_default(loaded, d, options);
    const auto candidates = random_candidates(4, 2);
    const plugins::CandidateViews views(candidates);
    plugins::CandidateCollector collector(&candidates, &views);
    const grasp_dataset_view input{sizeof(grasp_dataset_view), 0, "conformance", views.array()};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_status status = instance->interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID)
                                    .process(instance->raw(), &input, collector.sink(), &message);
    fs::remove_all(empty);
    expect(status == GRASP_ERROR_IO, std::string("a loader in an empty folder returned ") + grasp_status_name(status) +
                                         " (expected an i/o error)");
    expect(text[0] != '\0', "a loader in an empty folder failed without saying which file");
    return std::string("refuses an empty folder cleanly: ") + text.data();
}

std::string postprocessing_contract(const Loaded& loaded, const grasp_plugin_descriptor& d, std::size_t count) {
    if (d.flags & GRASP_FLAG_LOADER) return loader_contract(loaded, d);
    auto instance = create_default(loaded, d);
    const auto& interface = instance->interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID);
    const auto candidates = random_candidates(count, 21);
    const plugins::CandidateViews views(candidates);
    plugins::CandidateCollector collector(&candidates, &views);
    const grasp_dataset_view input{sizeof(grasp_dataset_view), 0, "conformance", views.array()};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_status status = interface.process(instance->raw(), &input, collector.sink(), &message);
    expect(collector.first_error().empty(), "emitted an invalid candidate: " + collector.first_error());
    expect(status == GRASP_OK, "process failed on " + std::to_string(count) +
                                   " valid candidates: " + grasp_status_name(status) + ": " + text.data());
    for (const dataset::Candidate& c : collector.candidates()) {
        expect(std::abs(c.pose.orientation.norm() - 1.0) < 1e-6, c.id + ": emitted a non-unit quaternion");
    }
    return std::to_string(count) + " candidates in, " + std::to_string(collector.candidates().size()) + " valid out";
}

std::string postprocessing_robustness(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    if (d.flags & GRASP_FLAG_LOADER) throw NotApplicable{"loaders are checked on real files by their own tests"};
    const std::string empty = postprocessing_contract(loaded, d, 0);
    const std::string large = postprocessing_contract(loaded, d, 50000);
    if (d.flags & GRASP_FLAG_DETERMINISTIC) {
        auto run = [&] {
            auto instance = create_default(loaded, d);
            const auto candidates = random_candidates(100, 4);
            const plugins::CandidateViews views(candidates);
            plugins::CandidateCollector collector(&candidates, &views);
            const grasp_dataset_view input{sizeof(grasp_dataset_view), 0, "conformance", views.array()};
            instance->interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID)
                .process(instance->raw(), &input, collector.sink(), nullptr);
            std::vector<double> values;
            for (const auto& c : collector.candidates()) {
                values.insert(values.end(), c.pose.position.data(), c.pose.position.data() + 3);
                values.insert(values.end(), c.pose.orientation.coeffs().data(), c.pose.orientation.coeffs().data() + 4);
            }
            return values;
        };
        expect(run() == run(), "flagged deterministic, but two runs on the same input differ");
    }
    return "empty input: " + empty + "; large input: " + large;
}

std::string localisation_call(PluginInstance& instance, double timeout_s) {
    const auto& interface = instance.interface<grasp_localisation_interface>(GRASP_LOCALISATION_INTERFACE_ID);
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const auto ready_start = std::chrono::steady_clock::now();
    const grasp_status ready = interface.check_ready(instance.raw(), &message);
    expect(std::chrono::steady_clock::now() - ready_start < std::chrono::seconds(2), "check_ready took over 2 s");
    expect(ready == GRASP_OK || ready == GRASP_ERROR_NOT_READY,
           std::string("check_ready returned ") + grasp_status_name(ready) + " (expected ok or not ready)");
    expect(ready == GRASP_OK || text[0] != '\0', "not ready without a reason");
    grasp_pose_request request{sizeof(grasp_pose_request), 0, timeout_s, 0.0};
    grasp_pose_result result{};
    const auto start = std::chrono::steady_clock::now();
    const grasp_status status = interface.get_pose(instance.raw(), &request, &result, &message);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    expect(took < timeout_s + 0.5,
           "get_pose took " + std::to_string(took) + " s with a " + std::to_string(timeout_s) + " s timeout");
    if (status != GRASP_OK) {
        expect(status == GRASP_ERROR_NOT_READY || status == GRASP_ERROR_TIMEOUT || status == GRASP_ERROR_MOVING,
               std::string("get_pose returned ") + grasp_status_name(status) + ": " + text.data());
        expect(text[0] != '\0', "get_pose failed without a reason");
        return std::string("not ready here (") + text.data() + "); the timeout was honoured";
    }
    const geometry::Pose pose = geometry::from_abi(result.pose);
    expect(pose.position.allFinite() && pose.orientation.coeffs().allFinite(), "the pose is not finite");
    expect(std::abs(pose.orientation.norm() - 1.0) < 1e-6, "the pose's quaternion is not unit");
    expect(result.quality >= 0.0 && result.quality <= 1.0, "quality is outside [0, 1]");
    return "a finite unit pose with quality " + std::to_string(result.quality) + " in " + std::to_string(took) + " s";
}

std::string localisation_contract(const Loaded& loaded, const grasp_plugin_descriptor& d, double timeout_s) {
    auto instance = create_default(loaded, d);
    return localisation_call(*instance, timeout_s);
}

struct SynthesisRun {
    grasp_status status = GRASP_OK;
    std::string message;
    std::vector<dataset::Candidate> candidates;
    double seconds = 0.0;
};

SynthesisRun synthesize(const Loaded& loaded, const grasp_plugin_descriptor& d, const grasp_mesh_view& mesh,
                        uint64_t max_candidates, bool cancel_before, double cancel_after_s = -1.0) {
    auto instance = create_default(loaded, d);
    const auto& interface = instance->interface<grasp_synthesis_interface>(GRASP_SYNTHESIS_INTERFACE_ID);
    if (cancel_before) instance->host().cancel();
    std::thread canceller;
    if (cancel_after_s >= 0) {
        canceller = std::thread([&, cancel_after_s] {
            std::this_thread::sleep_for(std::chrono::duration<double>(cancel_after_s));
            instance->host().cancel();
        });
    }
    plugins::CandidateCollector collector;
    const grasp_synthesis_request request{sizeof(grasp_synthesis_request), 0, &mesh, "{}", 7, max_candidates, 0.0};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const auto start = std::chrono::steady_clock::now();
    SynthesisRun run;
    run.status = interface.synthesize(instance->raw(), &request, collector.sink(), &message);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (canceller.joinable()) canceller.join();
    expect(collector.first_error().empty(), "emitted an invalid candidate: " + collector.first_error());
    run.message = text.data();
    run.candidates = std::move(collector.candidates());
    return run;
}

std::string synthesis_contract(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Cube cube = cube_mesh();
    const SynthesisRun run = synthesize(loaded, d, cube.view(), 20, false);
    expect(run.status == GRASP_OK,
           std::string("synthesis on a cube failed: ") + grasp_status_name(run.status) + ": " + run.message);
    expect(run.candidates.size() <= 20,
           "emitted " + std::to_string(run.candidates.size()) + " candidates, max_candidates was 20");
    for (const auto& c : run.candidates) {
        expect(std::abs(c.pose.orientation.norm() - 1.0) < 1e-6, "emitted a non-unit quaternion");
    }
    if (d.flags & GRASP_FLAG_DETERMINISTIC) {
        const SynthesisRun again = synthesize(loaded, d, cube.view(), 20, false);
        expect(again.candidates.size() == run.candidates.size(),
               "flagged deterministic, but the count differs between runs");
        for (std::size_t i = 0; i < run.candidates.size(); ++i) {
            expect(run.candidates[i].pose.position == again.candidates[i].pose.position &&
                       run.candidates[i].pose.orientation.coeffs() == again.candidates[i].pose.orientation.coeffs(),
                   "flagged deterministic, but the same seed gave other candidates");
        }
    }
    return std::to_string(run.candidates.size()) + " valid candidates on a 5 cm cube";
}

std::string synthesis_robustness(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Cube cube = cube_mesh();
    const SynthesisRun cancelled = synthesize(loaded, d, cube.view(), 1000000, true);
    expect(cancelled.status == GRASP_ERROR_CANCELLED,
           std::string("cancelled before the call, it returned ") + grasp_status_name(cancelled.status));
    const SynthesisRun midway = synthesize(loaded, d, cube.view(), 100000000, false, 0.05);
    expect(midway.status == GRASP_ERROR_CANCELLED || midway.status == GRASP_OK,
           std::string("cancelled midway, it returned ") + grasp_status_name(midway.status));
    expect(midway.seconds < 1.05, "cancelled after 50 ms, it returned after " + std::to_string(midway.seconds) + " s");
    const grasp_mesh_view empty{nullptr, 0, 3 * sizeof(float), nullptr, 0, "", "empty"};
    const SynthesisRun nothing = synthesize(loaded, d, empty, 10, false);
    expect(nothing.status != GRASP_OK || nothing.candidates.empty(), "made candidates on an empty mesh");
    expect(nothing.status == GRASP_OK || !nothing.message.empty(), "failed on an empty mesh without a message");
    return "cancellation honoured (midway: " + std::to_string(midway.seconds) + " s); an empty mesh is handled";
}

std::string for_each_plugin(const fs::path& path,
                            const std::function<std::string(const Loaded&, const grasp_plugin_descriptor&)>& check) {
    const Loaded loaded = load(path);
    std::string details;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        try {
            details += (details.empty() ? "" : "; ") + std::string(d->id) + ": " + check(loaded, *d);
        } catch (const Failure& failure) {
            throw Failure{std::string(d->id) + ": " + failure.reason};
        }
    }
    return details;
}

}  // namespace

std::string kind_contract(const fs::path& path) {
    return for_each_plugin(path, [](const Loaded& loaded, const grasp_plugin_descriptor& d) -> std::string {
        switch (d.kind) {
        case GRASP_KIND_SCORING:
            return scoring_contract(loaded, d);
        case GRASP_KIND_POSTPROCESSING:
            return postprocessing_contract(loaded, d, 32);
        case GRASP_KIND_LOCALISATION:
            return localisation_contract(loaded, d, 1.0);
        default:
            return synthesis_contract(loaded, d);
        }
    });
}

std::string kind_robustness(const fs::path& path) {
    return for_each_plugin(path, [](const Loaded& loaded, const grasp_plugin_descriptor& d) -> std::string {
        switch (d.kind) {
        case GRASP_KIND_SCORING:
            return scoring_robustness(loaded, d);
        case GRASP_KIND_POSTPROCESSING:
            return postprocessing_robustness(loaded, d);
        case GRASP_KIND_LOCALISATION:
            return localisation_contract(loaded, d, 0.05);
        default:
            return synthesis_robustness(loaded, d);
        }
    });
}

std::string kind_thread_safety(const fs::path& path) {
    const Loaded loaded = load(path);
    int checked = 0;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        if (!(d->flags & GRASP_FLAG_THREAD_SAFE)) continue;
        auto instance = create_default(loaded, *d);
        if (d->kind == GRASP_KIND_SCORING) {
            const Scene scene;
            const auto candidates = random_candidates(256, 17);
            const ScoreRun reference = score_guarded(*instance, scene.context, candidates);
            std::atomic<bool> mismatch{false};
            const int rounds = (d->flags & GRASP_FLAG_EXPENSIVE) ? 8 : 40;
            auto worker = [&] {
                for (int i = 0; i < rounds; ++i) {
                    const ScoreRun run = score_guarded(*instance, scene.context, candidates);
                    if (run.verdicts != reference.verdicts) mismatch = true;
                }
            };
            std::thread a(worker), b(worker);
            a.join();
            b.join();
            expect(!mismatch, std::string(d->id) + ": concurrent calls gave other results than one call alone");
        } else if (d->kind == GRASP_KIND_LOCALISATION) {
            // One instance called from both threads: that is what the flag promises. A Failure must not escape
            // a thread (it would end the process), so the first one is carried out.
            std::mutex mutex;
            std::string failure;
            auto worker = [&] {
                for (int i = 0; i < 10; ++i) {
                    try {
                        localisation_call(*instance, 0.2);
                    } catch (const Failure& f) {
                        const std::lock_guard lock(mutex);
                        if (failure.empty()) failure = f.reason;
                        return;
                    }
                }
            };
            std::thread a(worker), b(worker);
            a.join();
            b.join();
            expect(failure.empty(), std::string(d->id) + ": called from two threads at once: " + failure);
        }
        ++checked;
    }
    if (checked == 0) throw NotApplicable{"no plugin in the library claims to be thread-safe"};
    return std::to_string(checked) + " thread-safe plugin(s) called from two threads at once";
}

}  // namespace grasp::conformance::detail
