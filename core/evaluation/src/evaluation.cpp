#include <grasp/evaluation/evaluation.hpp>
#include <grasp/evaluation/evaluation_steps.hpp>

#include <grasp/config/gripper_description.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/geometry/mesh_surface.hpp>
#include <grasp/scene/scene_files.hpp>
#include <grasp/util/diagnostic.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace grasp::evaluation {

namespace fs = std::filesystem;

namespace {

constexpr std::array<const char*, 4> rate_names{"GPSR", "GRSR", "GHSR", "HGSR"};

[[noreturn]] void refuse(const fs::path& file, const std::string& key, const std::string& message) {
    throw InputError({{Severity::error, {file, 0, 0}, key, message}});
}

// Physics' gripper, from the description as the hosts read it (config::read_gripper_description).
physics::Gripper gripper_of(const fs::path& file) {
    const config::GripperModel model = config::read_gripper_description(file);
    if (const auto* cup = std::get_if<sdk::SuctionCup>(&model)) {
        physics::SuctionCup out;
        out.lip_radius_m = cup->lip_length_m / 2.0;
        if (cup->lip_width_m != cup->lip_length_m) out.lip_radius_y_m = cup->lip_width_m / 2.0;
        out.cup_height_m = cup->cup_height_m;
        out.body_radius_m = cup->body_radius_m;
        out.compliance_m = cup->compliance_m;
        out.vacuum_pa = 1000.0 * cup->vacuum_kpa;
        return out;
    }
    physics::ParallelJaw jaw;
    static_cast<sdk::ParallelJaw&>(jaw) = std::get<sdk::ParallelJaw>(model);
    return jaw;
}

// The grasp's opening: the dataset's `width`, else the gripper parameter the registry calls grasp_width.
std::optional<double> width_of(const dataset::Candidate& candidate, const dataset::Registry& registry) {
    if (const auto width = dataset::extra_number(candidate, "width")) return width;
    return dataset::parameter(candidate, registry, "grasp_width");
}

std::vector<double> ranks(const std::vector<double>& values) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<double> rank(values.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
        for (std::size_t k = i; k <= j; ++k) rank[order[k]] = (static_cast<double>(i + j) / 2.0) + 1.0;  // ties share
        i = j + 1;
    }
    return rank;
}

std::optional<double> spearman(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() < 3) return std::nullopt;
    const std::vector<double> ra = ranks(a), rb = ranks(b);
    const double n = static_cast<double>(a.size()), mean = (n + 1.0) / 2.0;
    double covariance = 0.0, va = 0.0, vb = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        covariance += (ra[i] - mean) * (rb[i] - mean);
        va += (ra[i] - mean) * (ra[i] - mean);
        vb += (rb[i] - mean) * (rb[i] - mean);
    }
    if (va == 0.0 || vb == 0.0) return std::nullopt;
    return covariance / std::sqrt(va * vb);
}

// The prediction stage: a jaw's grasp within its stroke and at or above the ε floor; a cup whose vacuum × area
// carries the heaviest weight drawn (its seal is what the trials test).
std::optional<Outcome> predicted_failure(const dataset::Candidate& candidate, const dataset::Registry& registry,
                                         std::optional<double> epsilon, const physics::Gripper& gripper,
                                         const EvaluationFile& e, double heaviest_kg) {
    if (const auto* cup = std::get_if<physics::SuctionCup>(&gripper)) {
        constexpr double gravity = 9.81;
        if (cup->holding_force_n() < heaviest_kg * gravity) return Outcome::vacuum_below_load;
        return std::nullopt;
    }
    const auto& jaw = std::get<physics::ParallelJaw>(gripper);
    const std::optional<double> width = width_of(candidate, registry);
    if (width && *width > jaw.stroke_max_m + 1e-9) return Outcome::outside_stroke;
    if (e.epsilon_floor > 0.0 && (!epsilon || *epsilon < e.epsilon_floor)) return Outcome::below_epsilon_floor;
    return std::nullopt;
}

// A jaw starts at the candidate's pre-grasp width (by the registry's name for it), as a robot pre-shapes it.
std::optional<double> pre_grasp_opening(const dataset::Candidate& candidate, const dataset::Registry& registry,
                                        const physics::Gripper& gripper) {
    const auto* jaw = std::get_if<physics::ParallelJaw>(&gripper);
    const std::optional<double> width = dataset::parameter(candidate, registry, "pre_grasp_width");
    if (!jaw || !width || !(*width > 0.0)) return std::nullopt;
    return std::min(*width, jaw->stroke_max_m);
}

bool passed(Outcome outcome, Phase stage) { return outcome == Outcome::success || phase_of(outcome) > stage; }

// The logs that apply to `dataset` (theirs by file name, or any) against its simulated candidates.
std::optional<RealTrials> real_trials(const std::vector<TrialLog>& logs, const DatasetReport& simulated,
                                      Phase last_stage) {
    RealTrials real;
    std::map<std::string, std::vector<const LoggedTrial*>> by_candidate;
    for (const TrialLog& log : logs) {
        if (!log.dataset.empty() && log.dataset != simulated.dataset.filename().string()) continue;
        real.logs.push_back(log.file);
        for (const LoggedTrial& t : log.trials) by_candidate[t.candidate].push_back(&t);
        real.trials += log.trials.size();
    }
    if (real.logs.empty()) return std::nullopt;
    std::map<std::string, const CandidateReport*> candidates;
    for (const CandidateReport& c : simulated.candidates) candidates[c.id] = &c;
    for (const auto& [id, trials] : by_candidate) {
        if (!candidates.count(id)) real.unknown_candidates.push_back(id);
    }
    for (int s = static_cast<int>(Phase::reaching); s <= static_cast<int>(last_stage); ++s) {
        const auto stage = static_cast<Phase>(s);
        RateReport rate{rate_names[static_cast<std::size_t>(s)], 0, 0, {}};
        Agreement agreement{rate.name, 0, 0, 0};
        for (const auto& [id, trials] : by_candidate) {
            std::uint64_t judged = 0, passes = 0;
            for (const LoggedTrial* t : trials) {
                judged += t->judged(stage);
                passes += t->passed(stage);
            }
            rate.trials += judged;
            rate.passed += passes;
            const auto found = candidates.find(id);
            if (judged == 0 || found == candidates.end() || found->second->trials == 0) continue;
            const CandidateReport& c = *found->second;
            int simulated_passes = 0;
            for (const auto& [code, count] : c.outcomes) {
                if (const auto outcome = outcome_named(code); outcome && passed(*outcome, stage))
                    simulated_passes += count;
            }
            const bool robot = 2 * passes >= judged;
            ++agreement.candidates;
            agreement.simulated_agrees += (2 * simulated_passes >= c.trials) == robot;
            agreement.analytic_agrees += c.predicted == robot;
        }
        rate.interval = wilson_interval(rate.passed, rate.trials);
        real.rates.push_back(rate);
        real.agreement.push_back(agreement);
    }
    return real;
}

}  // namespace

namespace {

// The candidates to evaluate, by their index in the dataset: the selection's, in its order, or the first
// max_candidates.
std::vector<std::size_t> chosen(const dataset::Dataset& dataset, const EvaluationFile& e, const Selected* selected) {
    std::vector<std::size_t> order;
    if (selected) {
        std::map<std::string, std::size_t> index;
        for (std::size_t i = 0; i < dataset.candidates.size(); ++i) index[dataset.candidates[i].id] = i;
        for (const std::string& id : selected->ranking) {
            const auto found = index.find(id);
            if (found == index.end()) throw std::logic_error("the selection chose " + id + ", not in the dataset");
            order.push_back(found->second);
        }
        return order;
    }
    const std::size_t count =
        e.max_candidates ? std::min(e.max_candidates, dataset.candidates.size()) : dataset.candidates.size();
    for (std::size_t i = 0; i < count; ++i) order.push_back(i);
    return order;
}

}  // namespace

EvaluationPlan plan_evaluation(const EvaluationFile& e, const std::vector<Selected>* selected) {
    if (selected && selected->size() != e.datasets.size()) {
        throw std::logic_error("a selection for each dataset, or none");
    }
    if (e.datasets.empty()) throw std::logic_error("the evaluation's synthesis job has not made its dataset");
    EvaluationPlan plan;
    const scene::Mesh mesh = scene::read_mesh(e.mesh, e.mesh_scale);
    plan.randomisation = e.randomisation;
    if (!e.mass_given) {
        const double volume = geometry::MeshSurface(mesh.vertices, mesh.triangles).volume();
        if (!(volume > 0.0)) {
            refuse(e.file, "object/mass_kg", "is needed: the mesh is not closed, so it has no volume to weigh");
        }
        plan.randomisation.mass_low_kg = plan.randomisation.mass_high_kg = 1000.0 * volume;  // water's density
    }
    try {
        plan.setup.object.parts = physics::convex_parts(mesh.vertices, mesh.triangles, e.decomposition);
    } catch (const std::invalid_argument& error) {
        refuse(e.mesh, "", error.what());
    }
    plan.setup.gripper = gripper_of(e.gripper);
    plan.setup.support = e.support;
    plan.setup.protocol = e.protocol;
    for (std::size_t d = 0; d < e.datasets.size(); ++d) {
        PlannedDataset planned{e.datasets[d], dataset::load_dataset(e.datasets[d]), {}, std::nullopt};
        if (planned.dataset.candidates.empty()) {
            refuse(e.datasets[d], "", "holds no candidate (candidate_<id>): there is nothing to judge");
        }
        if (selected) planned.selection = (*selected)[d];
        planned.order = chosen(planned.dataset, e, selected ? &(*selected)[d] : nullptr);
        plan.total_trials += planned.order.size() * static_cast<std::size_t>(e.trials);
        plan.datasets.push_back(std::move(planned));
    }
    return plan;
}

Tally::Tally(Phase last_stage) : stages_(static_cast<std::size_t>(last_stage) + 1) {}

void Tally::add(Outcome outcome, const TrialResult* simulated) {
    ++by_outcome_[static_cast<std::size_t>(outcome)];
    ++trials_;
    if (!simulated) return;
    if (simulated->hold_slip_mm) hold_slip_mm_.push_back(*simulated->hold_slip_mm);
    if (simulated->reached == Phase::handling) largest_tug_g_.push_back(simulated->largest_tug_g);
    if (simulated->time_to_drop_s) time_to_drop_s_.push_back(*simulated->time_to_drop_s);
}

void Tally::add_candidate(const CandidateReport& candidate) {
    if (!candidate.epsilon || candidate.trials == 0) return;
    epsilons_.push_back(*candidate.epsilon);
    success_rates_.push_back(static_cast<double>(candidate.successes) / candidate.trials);
}

void Tally::finish(DatasetReport& out) const {
    for (std::size_t s = 0; s < stages_; ++s) {
        std::uint64_t passes = 0;
        for (std::size_t o = 0; o < by_outcome_.size(); ++o) {
            if (passed(static_cast<Outcome>(o), static_cast<Phase>(s))) passes += by_outcome_[o];
        }
        out.rates.push_back({rate_names[s], passes, trials_, wilson_interval(passes, trials_)});
    }
    for (std::size_t o = 0; o < by_outcome_.size(); ++o) {
        if (by_outcome_[o] > 0) out.outcomes[name_of(static_cast<Outcome>(o))] = static_cast<int>(by_outcome_[o]);
    }
    out.hold_slip_mm = hold_slip_mm_;
    out.largest_tug_g = largest_tug_g_;
    out.time_to_drop_s = time_to_drop_s_;
    out.epsilon_rank_correlation = spearman(epsilons_, success_rates_);
}

CandidateReport run_candidate(const EvaluationPlan& plan, const dataset::Candidate& candidate, std::size_t index,
                              const EvaluationFile& e, const dataset::Registry& registry, const TrialRunner& run,
                              Tally& tally, const std::function<bool()>& after_trial) {
    if (!candidate.parent_frame_id.empty()) {
        throw InputError({{Severity::error, candidate.source.location(), candidate.id + "/parent_frame_id",
                           "an evaluation takes grasps in the object's frame (parent_frame_id: \"\")"}});
    }
    CandidateReport c;
    c.id = candidate.id;
    c.epsilon = dataset::extra_number(candidate, "epsilon");
    c.trials = e.trials;
    const std::optional<Outcome> refused =
        predicted_failure(candidate, registry, c.epsilon, plan.setup.gripper, e, plan.randomisation.mass_high_kg);
    c.predicted = !refused;
    TrialSetup setup = plan.setup;
    setup.candidate_in_object = candidate.pose;
    setup.pre_grasp_opening_m = pre_grasp_opening(candidate, registry, setup.gripper);
    for (int t = 0; t < e.trials; ++t) {
        Outcome outcome = refused.value_or(Outcome::success);
        std::optional<TrialResult> result;
        if (!refused && e.last_stage > Phase::prediction) {
            result = run(setup, draw_conditions(plan.randomisation, e.seed, index, static_cast<std::uint64_t>(t)));
            outcome = result->outcome;
        }
        tally.add(outcome, result ? &*result : nullptr);
        ++c.outcomes[name_of(outcome)];
        c.successes += outcome == Outcome::success;
        if (after_trial && !after_trial()) throw Cancelled();
    }
    tally.add_candidate(c);
    return c;
}

Report evaluate(const EvaluationFile& e, const physics::Engine& engine, const dataset::Registry& registry,
                const std::function<bool(std::size_t, std::size_t)>& progress, const std::vector<Selected>* selected) {
    const EvaluationPlan plan = plan_evaluation(e, selected);
    const TrialRunner simulate = [&engine](const TrialSetup& setup, const Conditions& conditions) {
        return run_trial(engine, setup, conditions);
    };
    Report report;
    report.engine = engine.name();
    std::size_t done = 0;
    if (progress && !progress(0, plan.total_trials)) throw Cancelled();
    const auto after_trial = [&] { return !progress || progress(++done, plan.total_trials); };
    for (const PlannedDataset& planned : plan.datasets) {
        DatasetReport out;
        out.dataset = planned.file;
        out.selection = planned.selection;
        Tally tally(e.last_stage);
        const auto start = std::chrono::steady_clock::now();
        for (const std::size_t i : planned.order) {
            out.candidates.push_back(
                run_candidate(plan, planned.dataset.candidates[i], i, e, registry, simulate, tally, after_trial));
        }
        out.run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        out.seconds_per_trial = tally.trials() ? out.run_seconds / static_cast<double>(tally.trials()) : 0.0;
        tally.finish(out);
        out.real = real_trials(e.trial_logs, out, e.last_stage);
        report.datasets.push_back(std::move(out));
    }
    return report;
}

namespace {

nlohmann::json rates_json(const std::vector<RateReport>& rates) {
    nlohmann::json out = nlohmann::json::array();
    for (const RateReport& r : rates) {
        out.push_back({{"name", r.name},
                       {"passed", r.passed},
                       {"trials", r.trials},
                       {"rate", r.trials ? static_cast<double>(r.passed) / static_cast<double>(r.trials) : 0.0},
                       {"wilson95", {r.interval.low, r.interval.high}}});
    }
    return out;
}

nlohmann::json real_json(const RealTrials& real) {
    nlohmann::json agreement = nlohmann::json::array();
    for (const Agreement& a : real.agreement) {
        agreement.push_back({{"rate", a.rate},
                             {"candidates", a.candidates},
                             {"simulated_agrees", a.simulated_agrees},
                             {"analytic_agrees", a.analytic_agrees}});
    }
    nlohmann::json logs = nlohmann::json::array();
    for (const auto& log : real.logs) logs.push_back(log.string());
    return {{"logs", logs},
            {"trials", real.trials},
            {"rates", rates_json(real.rates)},
            {"agreement", agreement},
            {"unknown_candidates", real.unknown_candidates}};
}

nlohmann::json synthesis_json(const Synthesised& s) {
    return {
        {"job", s.job.string()},
        {"plugin", s.plugin},
        {"candidates", s.candidates},
        {"seconds", s.seconds},
        {"cpu_seconds", s.cpu_seconds},
        {"seconds_per_candidate", s.candidates ? nlohmann::json(s.seconds_per_candidate()) : nlohmann::json()},
        {"cpu_seconds_per_candidate", s.candidates ? nlohmann::json(s.cpu_seconds_per_candidate()) : nlohmann::json()}};
}

}  // namespace

nlohmann::json to_json(const Report& report) {
    nlohmann::json out{{"engine", report.engine}, {"datasets", nlohmann::json::array()}};
    for (const DatasetReport& d : report.datasets) {
        const nlohmann::json rates = rates_json(d.rates);
        nlohmann::json candidates = nlohmann::json::array();
        for (const CandidateReport& c : d.candidates) {
            candidates.push_back({{"id", c.id},
                                  {"epsilon", c.epsilon ? nlohmann::json(*c.epsilon) : nlohmann::json()},
                                  {"predicted", c.predicted},
                                  {"trials", c.trials},
                                  {"successes", c.successes},
                                  {"outcomes", c.outcomes}});
        }
        out["datasets"].push_back(
            {{"dataset", d.dataset.string()},
             {"rates", rates},
             {"outcomes", d.outcomes},
             {"hold_slip_mm", d.hold_slip_mm},
             {"largest_tug_g", d.largest_tug_g},
             {"time_to_drop_s", d.time_to_drop_s},
             {"epsilon_rank_correlation",
              d.epsilon_rank_correlation ? nlohmann::json(*d.epsilon_rank_correlation) : nlohmann::json()},
             {"seconds", d.run_seconds},
             {"seconds_per_trial", d.seconds_per_trial},
             {"candidates", candidates},
             {"real", d.real ? real_json(*d.real) : nlohmann::json()},
             {"selection", d.selection
                               ? nlohmann::json{{"ranking", d.selection->ranking}, {"seconds", d.selection->seconds}}
                               : nlohmann::json()},
             {"synthesis", d.synthesis ? synthesis_json(*d.synthesis) : nlohmann::json()}});
    }
    return out;
}

}  // namespace grasp::evaluation
