#include <grasp/selection/selector.hpp>

#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/geometry/frame_tree.hpp>
#include <grasp/geometry/pose_json.hpp>
#include <grasp/plugins/instance.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <future>
#include <cmath>
#include <limits>
#include <numeric>

namespace grasp::selection {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Cascade load_cascade(const fs::path& file, const plugins::Catalog& catalog) {
    Cascade cascade;
    cascade.file = fs::absolute(file).lexically_normal();
    const YAML::Node root = config::load_yaml_file(cascade.file);
    std::vector<Diagnostic> diagnostics;
    if (!root.IsMap() || root.size() == 0) {
        diagnostics.push_back({Severity::error, config::location_of(root, cascade.file), "",
                               "a cascade is a map of <order>_<heuristic> entries, e.g. 0_depth"});
        throw InputError(diagnostics);
    }
    cascade.stages = plugins::read_steps(root, cascade.file, {"", "scoring", "scoring", "heuristic", "0_depth"}, catalog,
                                         diagnostics);
    if (has_errors(diagnostics)) throw InputError(diagnostics);
    return cascade;
}

namespace {

std::vector<std::size_t> numbers_of(const std::vector<dataset::Candidate>& candidates) {
    std::vector<std::size_t> numbers(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (!dataset::parse_candidate_id(candidates[i].id, numbers[i])) numbers[i] = std::numeric_limits<std::size_t>::max();
    }
    return numbers;
}

}  // namespace

PreparedDataset::PreparedDataset(dataset::Dataset dataset, fs::path source)
    : dataset_(std::move(dataset)), views_(dataset_.candidates), numbers_(numbers_of(dataset_.candidates)),
      source_(std::move(source)) {}

std::shared_ptr<const PreparedDataset> PreparedDataset::load(const fs::path& file) {
    return std::make_shared<const PreparedDataset>(dataset::load_dataset(file), file);
}

struct Selector::Stage {
    const plugins::Step* step;
    std::unique_ptr<plugins::PluginInstance> instance;
    const grasp_scoring_interface* interface;
    bool expensive;
};

Selector::Selector(Cascade cascade) : cascade_(std::move(cascade)) {
    for (const plugins::Step& step : cascade_.stages) {
        plugins::HostOptions host;
        host.config_dir = cascade_.file.parent_path();
        auto stage = std::make_unique<Stage>();
        stage->step = &step;
        try {
            stage->instance = std::make_unique<plugins::PluginInstance>(plugins::PluginLibrary::open(step.plugin.path),
                                                                        step.plugin.id, step.config, host);
            stage->interface = &stage->instance->interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID);
        } catch (const plugins::PluginError& e) {
            throw plugins::PluginError(step.key + ": " + e.what());
        }
        stage->expensive = (step.plugin.flags & GRASP_FLAG_EXPENSIVE) != 0;
        stages_.push_back(std::move(stage));
    }
}

Selector::~Selector() = default;

namespace {

constexpr double not_evaluated = std::numeric_limits<double>::quiet_NaN();

// The request as the ABI sees it: every named frame resolved to the world, with storage for the strings.
class Context {
public:
    explicit Context(const Request& request) {
        geometry::FrameTree tree;
        tree.set("object", geometry::FrameTree::world, request.object_in_world);
        tree.set("tcp", geometry::FrameTree::world, request.tcp_in_world);
        for (const NamedFrame& frame : request.frames) {
            if (frame.name.empty() || frame.name == "world" || frame.name == "object" || frame.name == "tcp") {
                throw InputError({{Severity::error, {}, "frames/" + frame.name,
                                   "a named frame may not be empty or be called world, object or tcp"}});
            }
        }
        // Frames may name parents given after them: add those whose parent is known until none is left.
        std::vector<const NamedFrame*> pending;
        for (const NamedFrame& frame : request.frames) pending.push_back(&frame);
        while (!pending.empty()) {
            const std::size_t before = pending.size();
            for (auto it = pending.begin(); it != pending.end();) {
                const std::string parent = (*it)->parent.empty() ? geometry::FrameTree::world : (*it)->parent;
                if (!tree.contains(parent)) {
                    ++it;
                    continue;
                }
                try {
                    tree.set((*it)->name, parent, (*it)->pose);
                } catch (const geometry::FrameError& e) {
                    throw InputError({{Severity::error, {}, "frames/" + (*it)->name, e.what()}});
                }
                it = pending.erase(it);
            }
            if (pending.size() == before) {
                throw InputError({{Severity::error, {}, "frames/" + pending.front()->name,
                                   "parent frame '" + pending.front()->parent + "' is not given (or the frames form a cycle)"}});
            }
        }
        for (const NamedFrame& frame : request.frames) names_.push_back(frame.name);
        for (const std::string& name : names_) {
            frames_.push_back({name.c_str(), "", geometry::to_abi(tree.pose_of(name))});
        }
        context_.struct_size = sizeof(grasp_scoring_context);
        context_.object_in_world = geometry::to_abi(request.object_in_world);
        context_.tcp_in_world = geometry::to_abi(request.tcp_in_world);
        context_.frames = frames_.empty() ? nullptr : frames_.data();
        context_.frame_count = frames_.size();
        context_.scene_cloud = request.scene_cloud;
        context_.object_model = request.object_model;
        tree_ = std::move(tree);
    }
    const grasp_scoring_context* raw() const { return &context_; }
    const geometry::FrameTree& tree() const { return tree_; }

private:
    std::vector<std::string> names_;
    std::vector<grasp_named_pose> frames_;
    grasp_scoring_context context_{};
    geometry::FrameTree tree_;
};

// Per-candidate state of one request.
struct Ledger {
    std::vector<double> cost;     // so far, summed in the order the stages ran
    std::vector<double> total;    // every evaluated term summed in cascade order: the same whatever ran first
    std::vector<double> terms;    // candidate-major, one per stage
    std::vector<std::map<std::string, std::vector<double>>> details;
    std::size_t stage_count;
    double& term(std::size_t candidate, std::size_t stage) { return terms[candidate * stage_count + stage]; }
    // Sums are monotone in each nonnegative term, so a total is never below any partial sum of its terms.
    void finish(std::size_t candidate) {
        double sum = 0.0;
        for (std::size_t s = 0; s < stage_count; ++s) {
            if (!std::isnan(term(candidate, s))) sum += term(candidate, s);
        }
        total[candidate] = sum;
    }
};

// One chunk of a batch: its candidates' dataset indices. Chunks scored at once touch different candidates' details.
struct DetailTarget {
    const uint32_t* batch;
    std::size_t count;
    Ledger* ledger;
};

grasp_status collect_detail(void* data, uint64_t candidate_index, const char* key, const double* values,
                            uint64_t value_count) {
    auto* target = static_cast<DetailTarget*>(data);
    if (candidate_index >= target->count || key == nullptr || (values == nullptr && value_count > 0)) {
        return GRASP_ERROR_INVALID_ARGUMENT;
    }
    target->ledger->details[target->batch[candidate_index]][key].assign(values, values + value_count);
    return GRASP_OK;
}

// Candidates per thread below which a batch is not split (a thread start costs about as much as scoring these
// with a cheap heuristic).
constexpr std::size_t min_chunk = 2;

}  // namespace

Answer Selector::select(const Request& request) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto start = Clock::now();
    if (!request.dataset) throw InputError({{Severity::error, {}, "dataset", "the request names no dataset"}});
    if (request.top_k == 0) throw InputError({{Severity::error, {}, "top_k", "must be at least 1"}});
    const PreparedDataset& data = *request.dataset;
    const Context context(request);
    const std::size_t threads = std::max<std::size_t>(1, request.threads);
    const std::size_t count = data.views().size();
    Ledger ledger{std::vector<double>(count, 0.0), std::vector<double>(count, 0.0),
                  std::vector<double>(count * stages_.size(), not_evaluated),
                  std::vector<std::map<std::string, std::vector<double>>>(count), stages_.size()};

    Answer answer;
    answer.candidates = count;
    for (const auto& stage : stages_) {
        answer.stages.push_back({stage->step->key, stage->step->method, stage->expensive, 0, 0, {}, 0.0});
    }
    std::vector<bool> prepared(stages_.size(), false);
    std::array<char, 2048> text{};

    auto fail = [&](std::size_t s, const std::string& what) {
        throw plugins::PluginError(stages_[s]->step->key + " (" + stages_[s]->step->plugin.path.string() + "): " + what);
    };
    auto call_status = [&](std::size_t s, grasp_status status, const char* what) {
        if (status == GRASP_OK) return;
        fail(s, std::string(what) + ": " + grasp_status_name(status) + (text[0] ? ": " + std::string(text.data()) : ""));
    };
    auto prepare = [&](std::size_t s) {
        if (prepared[s]) return;
        text[0] = '\0';
        grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
        const grasp_status status = stages_[s]->interface->prepare(stages_[s]->instance->raw(), context.raw(), &message);
        if (status == GRASP_ERROR_INVALID_ARGUMENT) {  // the stage is fine; the request lacks what it needs
            throw InputError({{Severity::error, stages_[s]->step->location, stages_[s]->step->key,
                               "this request does not suit the stage: " + std::string(text.data())}});
        }
        call_status(s, status, "prepare");
        prepared[s] = true;
    };

    // Runs stage `s` on `batch` (dataset indices); returns the survivors, in the same order.
    std::vector<grasp_candidate> views;
    std::vector<double> costs;
    std::vector<int32_t> verdicts;
    auto run_stage = [&](std::size_t s, const std::vector<uint32_t>& batch) {
        prepare(s);
        const Stage& stage = *stages_[s];
        StageReport& report = answer.stages[s];
        const auto stage_start = Clock::now();
        views.clear();
        for (uint32_t i : batch) views.push_back(data.views()[i]);
        costs.assign(batch.size(), 0.0);
        verdicts.assign(batch.size(), GRASP_VERDICT_KEEP);
        // A thread-safe stage scores contiguous chunks on up to `threads` threads (this one included).
        const bool parallel = (stage.step->plugin.flags & GRASP_FLAG_THREAD_SAFE) != 0;
        const std::size_t chunks = parallel ? std::clamp<std::size_t>(batch.size() / min_chunk, 1, threads) : 1;
        auto score_chunk = [&](std::size_t c, std::array<char, 2048>& chunk_text) {
            const std::size_t begin = batch.size() * c / chunks, end = batch.size() * (c + 1) / chunks;
            DetailTarget target{batch.data() + begin, end - begin, &ledger};
            grasp_scoring_output output{costs.data() + begin, verdicts.data() + begin, end - begin, &target, &collect_detail};
            const grasp_candidate_array array{views.data() + begin, end - begin, sizeof(grasp_candidate)};
            chunk_text[0] = '\0';
            grasp_message message{chunk_text.data(), static_cast<uint32_t>(chunk_text.size()), 0};
            return stage.interface->score(stage.instance->raw(), context.raw(), &array, &output, &message);
        };
        std::vector<std::array<char, 2048>> texts(chunks);
        std::vector<std::future<grasp_status>> others;
        for (std::size_t c = 1; c < chunks; ++c) others.push_back(std::async(std::launch::async, score_chunk, c, std::ref(texts[c])));
        std::vector<grasp_status> statuses{score_chunk(0, texts[0])};
        for (auto& other : others) statuses.push_back(other.get());
        for (std::size_t c = 0; c < chunks; ++c) {
            text = texts[c];
            call_status(s, statuses[c], "score");
        }
        std::vector<uint32_t> survivors;
        survivors.reserve(batch.size());
        for (std::size_t k = 0; k < batch.size(); ++k) {
            const uint32_t i = batch[k];
            if (verdicts[k] != GRASP_VERDICT_KEEP) {
                const char* why = stage.interface->describe_verdict(stage.instance->raw(), verdicts[k]);
                ++report.reasons[why ? why : "reason " + std::to_string(verdicts[k])];
                ++report.discarded;
                continue;
            }
            if (!(costs[k] >= 0.0) || !std::isfinite(costs[k])) {
                fail(s, "score: cost " + std::to_string(costs[k]) + " for " + data.candidates()[i].id +
                            " (costs must be finite and not negative)");
            }
            ledger.term(i, s) = costs[k];
            ledger.cost[i] += costs[k];
            survivors.push_back(i);
        }
        report.evaluated += batch.size();
        report.seconds += std::chrono::duration<double>(Clock::now() - stage_start).count();
        return survivors;
    };

    std::vector<uint32_t> alive(count);
    std::iota(alive.begin(), alive.end(), 0u);
    // Cheap stages on everything (or every stage, in cascade order, when asked to evaluate all).
    for (std::size_t s = 0; s < stages_.size() && !alive.empty(); ++s) {
        if (stages_[s]->expensive && !request.evaluate_all) continue;
        alive = run_stage(s, alive);
    }
    // (cost, candidate number, index): a strict order, so rankings never depend on evaluation order.
    auto key_before = [&](double cost_a, uint32_t a, double cost_b, uint32_t b) {
        if (cost_a != cost_b) return cost_a < cost_b;
        if (data.number_of(a) != data.number_of(b)) return data.number_of(a) < data.number_of(b);
        return a < b;
    };
    auto by_cost_so_far = [&](uint32_t a, uint32_t b) { return key_before(ledger.cost[a], a, ledger.cost[b], b); };
    auto by_total = [&](uint32_t a, uint32_t b) { return key_before(ledger.total[a], a, ledger.total[b], b); };
    std::sort(alive.begin(), alive.end(), by_cost_so_far);

    std::vector<uint32_t> ranking;  // feasible, best first
    const bool lazy = !request.evaluate_all &&
                      std::any_of(stages_.begin(), stages_.end(), [](const auto& stage) { return stage->expensive; });
    if (!lazy) {
        for (uint32_t i : alive) ledger.finish(i);
        std::sort(alive.begin(), alive.end(), by_total);
        ranking.assign(alive.begin(), alive.begin() + static_cast<std::ptrdiff_t>(std::min(alive.size(), request.top_k)));
    } else {
        // Small batches keep the overshoot past the certain answer small while amortising plugin calls.
        const std::size_t batch_size = 8 * threads;
        std::size_t next = 0;
        while (next < alive.size()) {
            const uint32_t kth = ranking.size() >= request.top_k ? ranking[request.top_k - 1] : 0;
            if (ranking.size() >= request.top_k && !key_before(ledger.cost[alive[next]], alive[next], ledger.total[kth], kth)) break;
            std::vector<uint32_t> batch(alive.begin() + static_cast<std::ptrdiff_t>(next),
                                        alive.begin() + static_cast<std::ptrdiff_t>(std::min(alive.size(), next + batch_size)));
            next += batch.size();
            for (std::size_t s = 0; s < stages_.size() && !batch.empty(); ++s) {
                if (stages_[s]->expensive) batch = run_stage(s, batch);
            }
            for (uint32_t i : batch) {
                ledger.finish(i);
                ranking.insert(std::upper_bound(ranking.begin(), ranking.end(), i, by_total), i);
            }
            if (ranking.size() > request.top_k) ranking.resize(request.top_k);
        }
    }

    for (uint32_t i : ranking) {
        const dataset::Candidate& c = data.candidates()[i];
        RankedCandidate ranked;
        ranked.index = i;
        ranked.id = c.id;
        ranked.cost = ledger.total[i];
        ranked.terms.assign(ledger.terms.begin() + static_cast<std::ptrdiff_t>(i * stages_.size()),
                            ledger.terms.begin() + static_cast<std::ptrdiff_t>((i + 1) * stages_.size()));
        const std::string parent = c.parent_frame_id.empty() ? "object" : c.parent_frame_id;
        if (!context.tree().contains(parent)) {
            throw InputError({{Severity::error, c.source.location(), c.id + "/parent_frame_id",
                               "frame '" + parent + "' is not known to the request"}});
        }
        ranked.in_world = context.tree().pose_of(parent) * c.pose;
        ranked.in_object = request.object_in_world.inverse() * ranked.in_world;
        ranked.approach_in_world = ranked.in_world;
        ranked.approach_in_world.position -= request.approach_distance * (ranked.in_world.orientation * Eigen::Vector3d::UnitZ());
        ranked.method_type = c.method_type;
        ranked.gripper_type = c.gripper_type;
        ranked.gripper_parameters = c.gripper_parameters;
        ranked.dofs = c.dofs;
        ranked.details = std::move(ledger.details[i]);
        answer.ranking.push_back(std::move(ranked));
    }
    answer.feasible = !answer.ranking.empty();
    answer.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return answer;
}

namespace {


}  // namespace

nlohmann::json to_json(const Answer& answer) {
    nlohmann::json ranking = nlohmann::json::array();
    for (const RankedCandidate& r : answer.ranking) {
        nlohmann::json terms = nlohmann::json::object();
        for (std::size_t s = 0; s < r.terms.size(); ++s) {
            if (!std::isnan(r.terms[s])) terms[answer.stages[s].key] = r.terms[s];
        }
        ranking.push_back({{"id", r.id}, {"cost", r.cost}, {"terms", terms}});
    }
    nlohmann::json discarded = nlohmann::json::object();
    nlohmann::json stages = nlohmann::json::array();
    for (const StageReport& s : answer.stages) {
        discarded[s.key] = s.discarded;
        stages.push_back({{"stage", s.key},
                          {"heuristic", s.method},
                          {"expensive", s.expensive},
                          {"evaluated", s.evaluated},
                          {"discarded", s.discarded},
                          {"reasons", s.reasons},
                          {"seconds", s.seconds}});
    }
    nlohmann::json out{{"feasible", answer.feasible},
                       {"candidates", answer.candidates},
                       {"ranking", ranking},
                       {"discarded", discarded},
                       {"stages", stages},
                       {"seconds", answer.seconds}};
    if (const RankedCandidate* best = answer.best()) {
        nlohmann::json b{{"id", best->id},
                         {"cost", best->cost},
                         {"pose", geometry::pose_to_json(best->in_world)},
                         {"pose_in_object", geometry::pose_to_json(best->in_object)},
                         {"approach_pose", geometry::pose_to_json(best->approach_in_world)},
                         {"method_type", best->method_type},
                         {"gripper", {{"type", best->gripper_type}, {"parameters", best->gripper_parameters}, {"DOFs", best->dofs}}}};
        for (const auto& [key, values] : best->details) b[key] = values;
        out["best"] = b;
    } else {
        out["best"] = nullptr;
    }
    return out;
}

}  // namespace grasp::selection
