#include <grasp/evaluation/evaluation_file.hpp>

#include <grasp/config/yaml_file.hpp>
#include <grasp/util/diagnostic.hpp>
#include <grasp/util/installation.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

namespace grasp::evaluation {

namespace fs = std::filesystem;

namespace {

// One mapping of the file, read key by key: every key read is ticked off, and what is left over is refused.
class Section {
public:
    Section(const YAML::Node& node, std::string prefix, const fs::path& file, std::vector<Diagnostic>& diagnostics) :
        node_(node), prefix_(std::move(prefix)), file_(file), diagnostics_(diagnostics) {}

    bool valid() const { return node_ && node_.IsMap(); }

    YAML::Node take(const std::string& key) {
        taken_.push_back(key);
        return valid() ? node_[key] : YAML::Node();
    }

    // Refuses the keys nobody took; `known` lists them for the message.
    void finish(const std::string& known) {
        if (!valid()) return;
        for (const auto& entry : node_) {
            const std::string key = entry.first.as<std::string>();
            if (std::find(taken_.begin(), taken_.end(), key) == taken_.end()) {
                error(entry.first, key, "is not an evaluation key here (" + known + ")");
            }
        }
    }

    double number(const std::string& key, double fallback, double low, double high, const std::string& range) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) return fallback;
        double number = 0.0;
        if (!config::parse_double(value, number)) {
            error(value, key, "expected a number");
        } else if (!std::isfinite(number)) {
            error(value, key, "expected a finite number, not " + value.Scalar());
        } else if (!(number >= low && number <= high)) {
            error(value, key, "must be " + range);
        } else {
            return number;
        }
        return fallback;
    }

    long long integer(const std::string& key, long long fallback, long long low, long long high) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) return fallback;
        long long number = 0;
        if (!config::parse_integer(value, number)) {
            error(value, key, "expected a whole number");
        } else if (number < low || number > high) {
            error(value, key, "must be from " + std::to_string(low) + " to " + std::to_string(high));
        } else {
            return number;
        }
        return fallback;
    }

    // A number, or [low, high] with low <= high, each in [minimum, maximum].
    std::pair<double, double> range(const std::string& key, std::pair<double, double> fallback, double minimum,
                                    double maximum, const std::string& what) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) return fallback;
        const auto read = [&](const YAML::Node& item, double& out) {
            return config::parse_double(item, out) && std::isfinite(out) && out >= minimum && out <= maximum;
        };
        double low = 0.0, high = 0.0;
        if (value.IsScalar() && read(value, low)) return {low, low};
        if (value.IsSequence() && value.size() == 2 && read(value[0], low) && read(value[1], high) && low <= high) {
            return {low, high};
        }
        error(value, key, "expected " + what + ", or [low, high] with low <= high");
        return fallback;
    }

    fs::path path(const std::string& key, bool required) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) {
            if (required) error(node_, key, "is required");
            return {};
        }
        if (!value.IsScalar()) {
            error(value, key, "expected a path");
            return {};
        }
        return existing(value, key, value.Scalar());
    }

    fs::path existing(const YAML::Node& at, const std::string& key, const std::string& text) {
        const fs::path found = installation::beside_or_shipped(file_, text);
        std::error_code e;
        if (!fs::is_regular_file(found, e)) {
            error(at, key, "no such file: " + found.string());
            return {};
        }
        return found;
    }

    void error(const YAML::Node& at, const std::string& key, const std::string& message) {
        diagnostics_.push_back({Severity::error, config::location_of(at ? at : node_, file_), prefix_ + key, message});
    }

    const YAML::Node& node() const { return node_; }

private:
    YAML::Node node_;
    std::string prefix_;
    const fs::path& file_;
    std::vector<Diagnostic>& diagnostics_;
    std::vector<std::string> taken_;
};

// A nested mapping, or an error when the key holds something else.
Section section(Section& parent, const std::string& key, const std::string& prefix, const fs::path& file,
                std::vector<Diagnostic>& diagnostics) {
    const YAML::Node node = parent.take(key);
    if (node && !node.IsNull() && !node.IsMap()) parent.error(node, key, "expected a mapping");
    return Section(node && node.IsMap() ? node : YAML::Node(), prefix + key + "/", file, diagnostics);
}

}  // namespace

EvaluationFile read_evaluation_file(const fs::path& file, const std::vector<fs::path>& datasets_instead) {
    const YAML::Node root = config::load_yaml_file(file);
    std::vector<Diagnostic> diagnostics;
    EvaluationFile e;
    e.file = file;
    if (!root.IsMap()) {
        throw InputError(
            {{Severity::error, config::location_of(root, file), "", "expected a map (datasets, object, ...)"}});
    }
    Section top(root, "", file, diagnostics);

    const YAML::Node datasets = top.take("datasets");
    if (!datasets_instead.empty()) {
        e.datasets = datasets_instead;
    } else if (!datasets || !datasets.IsSequence() || datasets.size() == 0) {
        top.error(datasets, "datasets", "expected a list of dataset files");
    } else {
        for (std::size_t i = 0; i < datasets.size(); ++i) {
            const std::string key = "datasets/" + std::to_string(i);
            if (!datasets[i].IsScalar()) {
                top.error(datasets[i], key, "expected a path");
            } else if (fs::path found = top.existing(datasets[i], key, datasets[i].Scalar()); !found.empty()) {
                e.datasets.push_back(found);
            }
        }
    }

    Section object = section(top, "object", "", file, diagnostics);
    if (!object.valid()) top.error(root, "object", "is required: {mesh, mesh_scale, mass_kg}");
    e.mesh = object.valid() ? object.path("mesh", true) : fs::path();
    e.mesh_scale = object.number("mesh_scale", 1.0, 1e-6, 1000.0, "from 0.000001 to 1000 (model units to metres)");
    e.mass_given = object.valid() && object.node()["mass_kg"] && !object.node()["mass_kg"].IsNull();
    const auto mass = object.range("mass_kg", {0.1, 0.1}, 1e-4, 1000.0, "a mass from 0.0001 to 1000 kg");
    e.randomisation.mass_low_kg = mass.first;
    e.randomisation.mass_high_kg = mass.second;
    e.decomposition.parts = static_cast<int>(object.integer("parts", e.decomposition.parts, 1, 256));
    e.decomposition.voxels_along_longest_side =
        static_cast<int>(object.integer("voxels", e.decomposition.voxels_along_longest_side, 4, 200));
    object.finish("mesh, mesh_scale, mass_kg, parts, voxels");

    e.gripper = top.path("gripper", true);
    if (const YAML::Node support = top.take("support"); support && !support.IsNull()) {
        if (support.IsScalar() && (support.Scalar() == "table" || support.Scalar() == "none")) {
            e.support = support.Scalar() == "table";
        } else {
            top.error(support, "support", "expected table or none");
        }
    }
    if (const YAML::Node stages = top.take("stages"); stages && !stages.IsNull()) {
        static const std::array<const char*, 4> order{"prediction", "reaching", "holding", "handling"};
        bool prefix = stages.IsSequence() && stages.size() >= 1 && stages.size() <= order.size();
        for (std::size_t i = 0; prefix && i < stages.size(); ++i) {
            prefix = stages[i].IsScalar() && stages[i].Scalar() == order[i];
        }
        if (!prefix) {
            top.error(stages, "stages",
                      "expected the first stages of [prediction, reaching, holding, handling], in order: each "
                      "includes the one before");
        } else {
            e.last_stage = static_cast<Phase>(stages.size() - 1);
        }
    }
    e.trials = static_cast<int>(top.integer("trials", e.trials, 1, 100000));
    e.seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0, std::numeric_limits<long long>::max()));
    e.epsilon_floor = top.number("epsilon_floor", 0.0, 0.0, 1e6, "at least 0");
    e.max_candidates = static_cast<std::size_t>(top.integer("max_candidates", 0, 0, 100000000));
    const auto friction = top.range("friction", {0.2, 1.2}, 0.001, 10.0, "a friction coefficient from 0.001 to 10");
    e.randomisation.friction_low = friction.first;
    e.randomisation.friction_high = friction.second;

    Section noise = section(top, "pose_noise", "", file, diagnostics);
    e.randomisation.position_sigma_mm = noise.number("position_mm", 0.0, 0.0, 1000.0, "from 0 to 1000");
    e.randomisation.rotation_sigma_deg = noise.number("rotation_deg", 0.0, 0.0, 180.0, "from 0 to 180");
    noise.finish("position_mm, rotation_deg");

    Protocol& p = e.protocol;
    Section holding = section(top, "holding", "", file, diagnostics);
    p.lift_m = holding.number("lift_m", p.lift_m, 0.0, 10.0, "from 0 to 10 m");
    p.hold_s = holding.number("hold_s", p.hold_s, 0.01, 600.0, "from 0.01 to 600 s");
    p.max_slip_mm = holding.number("max_slip_mm", p.max_slip_mm, 0.01, 1000.0, "from 0.01 to 1000 mm");
    holding.finish("lift_m, hold_s, max_slip_mm");
    Section handling = section(top, "handling", "", file, diagnostics);
    p.rotation_deg = handling.number("rotation_deg", p.rotation_deg, 0.0, 180.0, "from 0 to 180");
    p.tug_g = handling.number("tug_g", p.tug_g, 0.0, 100.0, "from 0 to 100");
    p.tug_s = handling.number("tug_s", p.tug_s, 0.01, 60.0, "from 0.01 to 60 s");
    handling.finish("rotation_deg, tug_g, tug_s");
    Section approach = section(top, "approach", "", file, diagnostics);
    p.approach_distance_m = approach.number("distance_m", p.approach_distance_m, 0.001, 1.0, "from 0.001 to 1 m");
    approach.finish("distance_m");
    p.handling = e.last_stage == Phase::handling;
    p.holding = e.last_stage >= Phase::holding;

    top.finish(
        "datasets, object, gripper, support, stages, trials, seed, epsilon_floor, max_candidates, friction, "
        "pose_noise, holding, handling, approach");
    if (has_errors(diagnostics)) {
        std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
            return std::tie(a.location.line, a.location.column) < std::tie(b.location.line, b.location.column);
        });
        throw InputError(diagnostics);
    }
    return e;
}

}  // namespace grasp::evaluation
