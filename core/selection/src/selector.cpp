#include <grasp/selection/selector.hpp>

#include <grasp/dataset/candidate_json.hpp>

#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/geometry/frame_tree.hpp>
#include <grasp/geometry/pose_json.hpp>
#include <grasp/plugins/instance.hpp>

#include "chunk_workers.hpp"

#include <algorithm>
#include <array>
#include <chrono>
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
    cascade.stages = plugins::read_steps(root, cascade.file, {"", "scoring", "scoring", "heuristic", "0_depth"},
                                         catalog, diagnostics);
    if (has_errors(diagnostics)) throw InputError(diagnostics);
    return cascade;
}

namespace {

std::vector<std::size_t> numbers_of(const std::vector<dataset::Candidate>& candidates) {
    std::vector<std::size_t> numbers(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (!dataset::parse_candidate_id(candidates[i].id, numbers[i]))
            numbers[i] = std::numeric_limits<std::size_t>::max();
    }
    return numbers;
}

}  // namespace

PreparedDataset::PreparedDataset(dataset::Dataset dataset, fs::path source) :
    dataset_(std::move(dataset)),
    views_(dataset_.candidates),
    numbers_(numbers_of(dataset_.candidates)),
    source_(std::move(source)) {}

std::shared_ptr<const PreparedDataset> PreparedDataset::load(const fs::path& file, FileAccess access) {
    return std::make_shared<const PreparedDataset>(dataset::load_dataset(file, nullptr, access), file);
}

struct Selector::Stage {
    const plugins::Step* step;
    std::unique_ptr<plugins::PluginInstance> instance;
    const grasp_scoring_interface* interface;
    bool expensive;
};

Selector::Selector(Cascade cascade) : cascade_(std::move(cascade)), workers_(std::make_unique<ChunkWorkers>()) {
    for (const plugins::Step& step : cascade_.stages) {
        plugins::HostOptions host;
        host.config_dir = cascade_.file.parent_path();
        auto stage = std::make_unique<Stage>();
        stage->step = &step;
        stage->instance = plugins::instantiate(step, host);
        try {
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
                throw InputError({{Severity::error,
                                   {},
                                   "frames/" + frame.name,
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
                throw InputError(
                    {{Severity::error,
                      {},
                      "frames/" + pending.front()->name,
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
    std::vector<double> cost;   // so far, summed in the order the stages ran
    std::vector<double> total;  // every evaluated term summed in cascade order: the same whatever ran first
    std::vector<double> terms;  // candidate-major, one per stage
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

// Candidates per thread below which a batch is not split (handing a chunk to a worker costs about as much as
// scoring these with a cheap heuristic).
constexpr std::size_t min_chunk = 2;

// (cost, candidate number, index): a strict order, so rankings never depend on evaluation order.
bool ranks_before(const PreparedDataset& data, double cost_a, uint32_t a, double cost_b, uint32_t b) {
    if (cost_a != cost_b) return cost_a < cost_b;
    if (data.number_of(a) != data.number_of(b)) return data.number_of(a) < data.number_of(b);
    return a < b;
}

}  // namespace

// One request's evaluation: the stage runner over batches of candidates, and the eager and lazy rankings.
class Selector::Evaluation {
public:
    Evaluation(const Selector& selector, const Request& request) :
        stages_(selector.stages_),
        workers_(*selector.workers_),
        request_(request),
        data_(*request.dataset),
        context_(request),
        threads_(std::max<std::size_t>(1, request.threads)),
        prepared_(stages_.size(), false) {
        const std::size_t count = data_.views().size();
        ledger_ = {std::vector<double>(count, 0.0), std::vector<double>(count, 0.0),
                   std::vector<double>(count * stages_.size(), not_evaluated),
                   std::vector<std::map<std::string, std::vector<double>>>(count), stages_.size()};
        answer_.candidates = count;
        for (const auto& stage : stages_) {
            answer_.stages.push_back({stage->step->key, stage->step->method, stage->expensive, 0, 0, {}, 0.0});
        }
    }

    Answer run() {
        std::vector<uint32_t> alive(data_.views().size());
        std::iota(alive.begin(), alive.end(), 0u);
        // Cheap stages on everything (or every stage, in cascade order, when asked to evaluate all).
        for (std::size_t s = 0; s < stages_.size() && !alive.empty(); ++s) {
            if (stages_[s]->expensive && !request_.evaluate_all) continue;
            alive = run_stage(s, alive);
        }
        std::sort(alive.begin(), alive.end(),
                  [&](uint32_t a, uint32_t b) { return ranks_before(data_, ledger_.cost[a], a, ledger_.cost[b], b); });
        const bool lazy = !request_.evaluate_all && std::any_of(stages_.begin(), stages_.end(),
                                                                [](const auto& stage) { return stage->expensive; });
        for (uint32_t i : lazy ? rank_lazily(alive) : rank_eagerly(alive)) answer_.ranking.push_back(ranked(i));
        answer_.feasible = !answer_.ranking.empty();
        return std::move(answer_);
    }

private:
    bool by_total(uint32_t a, uint32_t b) const {
        return ranks_before(data_, ledger_.total[a], a, ledger_.total[b], b);
    }

    // Every stage has run on `alive`: the best top_k by total.
    std::vector<uint32_t> rank_eagerly(std::vector<uint32_t> alive) {
        for (uint32_t i : alive) ledger_.finish(i);
        std::sort(alive.begin(), alive.end(), [&](uint32_t a, uint32_t b) { return by_total(a, b); });
        alive.resize(std::min(alive.size(), request_.top_k));
        return alive;
    }

    // `alive` has passed the cheap stages and is sorted by cost so far. The expensive stages run on small batches in
    // that order until no candidate left can enter the top_k: its cost so far is a lower bound of its total, since
    // costs are never negative.
    std::vector<uint32_t> rank_lazily(const std::vector<uint32_t>& alive) {
        std::vector<uint32_t> ranking;  // feasible, best first
        // Small batches keep the overshoot past the certain answer small while amortising plugin calls.
        const std::size_t batch_size = 8 * threads_;
        std::size_t next = 0;
        while (next < alive.size()) {
            if (ranking.size() >= request_.top_k) {
                const uint32_t kth = ranking[request_.top_k - 1];
                if (!ranks_before(data_, ledger_.cost[alive[next]], alive[next], ledger_.total[kth], kth)) break;
            }
            const auto first = alive.begin() + static_cast<std::ptrdiff_t>(next);
            std::vector<uint32_t> batch(first,
                                        first + static_cast<std::ptrdiff_t>(std::min(alive.size() - next, batch_size)));
            next += batch.size();
            for (std::size_t s = 0; s < stages_.size() && !batch.empty(); ++s) {
                if (stages_[s]->expensive) batch = run_stage(s, batch);
            }
            for (uint32_t i : batch) {
                ledger_.finish(i);
                const auto at = std::upper_bound(ranking.begin(), ranking.end(), i,
                                                 [&](uint32_t a, uint32_t b) { return by_total(a, b); });
                ranking.insert(at, i);
            }
            if (ranking.size() > request_.top_k) ranking.resize(request_.top_k);
        }
        return ranking;
    }

    [[noreturn]] void fail(std::size_t s, const std::string& what) const {
        throw plugins::PluginError(stages_[s]->step->key + " (" + stages_[s]->step->plugin.path.string() +
                                   "): " + what);
    }

    void check(std::size_t s, grasp_status status, const char* what, const char* message) const {
        if (status == GRASP_OK) return;
        fail(s, std::string(what) + ": " + grasp_status_name(status) + (message[0] ? ": " + std::string(message) : ""));
    }

    void prepare(std::size_t s) {
        if (prepared_[s]) return;
        std::array<char, 2048> text{};
        grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
        const grasp_status status =
            stages_[s]->interface->prepare(stages_[s]->instance->raw(), context_.raw(), &message);
        if (status == GRASP_ERROR_INVALID_ARGUMENT) {  // the stage is fine; the request lacks what it needs
            throw InputError({{Severity::error, stages_[s]->step->location, stages_[s]->step->key,
                               "this request does not suit the stage: " + std::string(text.data())}});
        }
        check(s, status, "prepare", text.data());
        prepared_[s] = true;
    }

    // Runs stage `s` on `batch` (dataset indices); returns the survivors, in the same order.
    std::vector<uint32_t> run_stage(std::size_t s, const std::vector<uint32_t>& batch) {
        prepare(s);
        const Stage& stage = *stages_[s];
        StageReport& report = answer_.stages[s];
        const auto stage_start = Clock::now();
        score(s, batch);
        std::vector<uint32_t> survivors;
        survivors.reserve(batch.size());
        for (std::size_t k = 0; k < batch.size(); ++k) {
            const uint32_t i = batch[k];
            if (verdicts_[k] != GRASP_VERDICT_KEEP) {
                const char* why = stage.interface->describe_verdict(stage.instance->raw(), verdicts_[k]);
                ++report.reasons[why ? why : "reason " + std::to_string(verdicts_[k])];
                ++report.discarded;
                continue;
            }
            if (!(costs_[k] >= 0.0) || !std::isfinite(costs_[k])) {
                fail(s, "score: cost " + std::to_string(costs_[k]) + " for " + data_.candidates()[i].id +
                            " (costs must be finite and not negative)");
            }
            ledger_.term(i, s) = costs_[k];
            ledger_.cost[i] += costs_[k];
            survivors.push_back(i);
        }
        report.evaluated += batch.size();
        report.seconds += std::chrono::duration<double>(Clock::now() - stage_start).count();
        return survivors;
    }

    // Fills costs_ and verdicts_ for `batch`. A thread-safe stage scores contiguous chunks on up to `threads`
    // threads (this one included).
    void score(std::size_t s, const std::vector<uint32_t>& batch) {
        const Stage& stage = *stages_[s];
        views_.clear();
        for (uint32_t i : batch) views_.push_back(data_.views()[i]);
        costs_.assign(batch.size(), 0.0);
        verdicts_.assign(batch.size(), GRASP_VERDICT_KEEP);
        const bool parallel = (stage.step->plugin.flags & GRASP_FLAG_THREAD_SAFE) != 0;
        const std::size_t chunks = parallel ? std::clamp<std::size_t>(batch.size() / min_chunk, 1, threads_) : 1;
        texts_.resize(chunks);
        statuses_.assign(chunks, GRASP_OK);
        workers_.run(chunks, [&](std::size_t c) {
            const std::size_t begin = batch.size() * c / chunks, end = batch.size() * (c + 1) / chunks;
            DetailTarget target{batch.data() + begin, end - begin, &ledger_};
            grasp_scoring_output output{costs_.data() + begin, verdicts_.data() + begin, end - begin, &target,
                                        &collect_detail};
            const grasp_candidate_array array{views_.data() + begin, end - begin, sizeof(grasp_candidate)};
            texts_[c][0] = '\0';
            grasp_message message{texts_[c].data(), static_cast<uint32_t>(texts_[c].size()), 0};
            statuses_[c] = stage.interface->score(stage.instance->raw(), context_.raw(), &array, &output, &message);
        });
        for (std::size_t c = 0; c < chunks; ++c) check(s, statuses_[c], "score", texts_[c].data());
    }

    RankedCandidate ranked(uint32_t i) {
        const dataset::Candidate& c = data_.candidates()[i];
        RankedCandidate ranked;
        ranked.index = i;
        ranked.id = c.id;
        ranked.cost = ledger_.total[i];
        ranked.terms.assign(ledger_.terms.begin() + static_cast<std::ptrdiff_t>(i * stages_.size()),
                            ledger_.terms.begin() + static_cast<std::ptrdiff_t>((i + 1) * stages_.size()));
        const std::string parent = c.parent_frame_id.empty() ? "object" : c.parent_frame_id;
        if (!context_.tree().contains(parent)) {
            throw InputError({{Severity::error, c.source.location(), c.id + "/parent_frame_id",
                               "frame '" + parent + "' is not known to the request"}});
        }
        ranked.in_world = context_.tree().pose_of(parent) * c.pose;
        ranked.in_object = request_.object_in_world.inverse() * ranked.in_world;
        ranked.approach_in_world = ranked.in_world;
        ranked.approach_in_world.position -=
            request_.approach_distance * (ranked.in_world.orientation * Eigen::Vector3d::UnitZ());
        ranked.method_type = c.method_type;
        ranked.gripper_type = c.gripper_type;
        ranked.gripper_parameters = c.gripper_parameters;
        ranked.dofs = c.dofs;
        ranked.details = std::move(ledger_.details[i]);
        return ranked;
    }

    const std::vector<std::unique_ptr<Stage>>& stages_;
    ChunkWorkers& workers_;
    const Request& request_;
    const PreparedDataset& data_;
    const Context context_;
    const std::size_t threads_;
    std::vector<bool> prepared_;
    Ledger ledger_;
    Answer answer_;
    // A batch's buffers, kept between stages and batches.
    std::vector<grasp_candidate> views_;
    std::vector<double> costs_;
    std::vector<int32_t> verdicts_;
    std::vector<std::array<char, 2048>> texts_;
    std::vector<grasp_status> statuses_;
};

Answer Selector::select(const Request& request) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto start = Clock::now();
    if (!request.dataset) throw InputError({{Severity::error, {}, "dataset", "the request names no dataset"}});
    if (request.top_k == 0) throw InputError({{Severity::error, {}, "top_k", "must be at least 1"}});
    Answer answer = Evaluation(*this, request).run();
    answer.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return answer;
}

nlohmann::json to_json(const Answer& answer, const PreparedDataset& dataset) {
    nlohmann::json ranking = nlohmann::json::array();
    for (const RankedCandidate& r : answer.ranking) {
        nlohmann::json terms = nlohmann::json::object();
        for (std::size_t s = 0; s < r.terms.size(); ++s) {
            if (!std::isnan(r.terms[s])) terms[answer.stages[s].key] = r.terms[s];
        }
        ranking.push_back({{"id", r.id},
                           {"cost", r.cost},
                           {"terms", terms},
                           {"candidate", dataset::to_json(dataset.candidates().at(r.index))}});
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
        nlohmann::json b{
            {"id", best->id},
            {"cost", best->cost},
            {"pose", geometry::pose_to_json(best->in_world)},
            {"pose_in_object", geometry::pose_to_json(best->in_object)},
            {"approach_pose", geometry::pose_to_json(best->approach_in_world)},
            {"method_type", best->method_type},
            {"gripper",
             {{"type", best->gripper_type}, {"parameters", best->gripper_parameters}, {"DOFs", best->dofs}}}};
        nlohmann::json details = nlohmann::json::object();
        for (const auto& [key, values] : best->details) details[key] = values;
        b["details"] = std::move(details);
        out["best"] = b;
    } else {
        out["best"] = nullptr;
    }
    return out;
}

}  // namespace grasp::selection
