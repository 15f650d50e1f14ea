#include <grasp/evaluation/trial_log.hpp>

#include <grasp/config/section.hpp>
#include <grasp/config/yaml_file.hpp>

namespace grasp::evaluation {

namespace fs = std::filesystem;
using config::Section;

bool LoggedTrial::judged(Phase stage) const {
    return reached >= stage || (outcome != Outcome::success && phase_of(outcome) <= stage);
}

bool LoggedTrial::passed(Phase stage) const {
    return judged(stage) && (outcome == Outcome::success || phase_of(outcome) > stage);
}

namespace {

std::optional<Phase> phase_named(const std::string& name) {
    for (const Phase phase : {Phase::prediction, Phase::reaching, Phase::holding, Phase::handling}) {
        if (name == name_of(phase)) return phase;
    }
    return std::nullopt;
}

LoggedTrial read_trial(Section& entry, const YAML::Node& node) {
    LoggedTrial t;
    t.line = static_cast<int>(config::location_of(node, {}).line);
    const YAML::Node candidate = entry.take("candidate");
    if (!candidate || !candidate.IsScalar() || candidate.Scalar().rfind("candidate_", 0) != 0) {
        entry.error(candidate, "candidate", "expected a candidate's key (candidate_<id>)");
    } else {
        t.candidate = candidate.Scalar();
    }
    const YAML::Node outcome = entry.take("outcome");
    const auto code = outcome && outcome.IsScalar() ? outcome_named(outcome.Scalar()) : std::nullopt;
    if (code) t.outcome = *code;
    if (!code)
        entry.error(outcome, "outcome", "expected an outcome code of docs/evaluation.md (SUCCESS, NO_CONTACT, ...)");
    const YAML::Node reached = entry.take("reached");
    const auto phase = reached && reached.IsScalar() ? phase_named(reached.Scalar()) : std::nullopt;
    if (!phase) {
        entry.error(reached, "reached", "expected the last phase entered: prediction, reaching, holding or handling");
    } else {
        t.reached = *phase;
        if (code && t.outcome != Outcome::success && phase_of(t.outcome) > t.reached) {
            entry.error(reached, "reached",
                        std::string(name_of(t.outcome)) + " fails in " + name_of(phase_of(t.outcome)) +
                            ", after the phase reached");
        }
    }
    const auto optional_number = [&](const char* key, const char* range) -> std::optional<double> {
        if (!entry.valid() || !entry.node()[key]) return std::nullopt;
        return entry.number(key, 0.0, 0.0, 1e9, range);
    };
    t.slip_mm = optional_number("slip_mm", "at least 0 mm");
    t.time_s = optional_number("time_s", "at least 0 s");
    if (const YAML::Node note = entry.take("note"); note && note.IsScalar()) {
        t.note = note.Scalar();
    } else if (note && !note.IsNull()) {
        entry.error(note, "note", "expected text");
    }
    entry.finish("candidate, outcome, reached, slip_mm, time_s, note");
    return t;
}

}  // namespace

TrialLog read_trial_log(const fs::path& file) {
    const YAML::Node root = config::load_yaml_file(file);
    if (!root.IsMap()) {
        throw InputError({{Severity::error, config::location_of(root, file), "", "expected a map (format, trials)"}});
    }
    std::vector<Diagnostic> diagnostics;
    TrialLog log;
    log.file = file;
    Section top(root, "", file, diagnostics);
    const YAML::Node format = top.take("format");
    if (!format || !format.IsScalar() || format.Scalar() != trial_log_format) {
        top.error(format, "format", std::string("expected ") + trial_log_format);
    }
    if (const YAML::Node dataset = top.take("dataset"); dataset && dataset.IsScalar()) {
        log.dataset = fs::path(dataset.Scalar()).filename().string();
    } else if (dataset && !dataset.IsNull()) {
        top.error(dataset, "dataset", "expected the dataset's file name");
    }
    const YAML::Node trials = top.take("trials");
    if (!trials || !trials.IsSequence()) {
        top.error(trials, "trials", "expected a list of trials");
    } else {
        for (std::size_t i = 0; i < trials.size(); ++i) {
            const std::string key = "trials/" + std::to_string(i);
            if (!trials[i].IsMap()) {
                top.error(trials[i], key, "expected a trial {candidate, outcome, reached, ...}");
                continue;
            }
            Section entry(trials[i], key + "/", file, diagnostics);
            log.trials.push_back(read_trial(entry, trials[i]));
        }
    }
    top.finish("format, dataset, trials");
    config::throw_in_file_order(diagnostics);
    return log;
}

}  // namespace grasp::evaluation
