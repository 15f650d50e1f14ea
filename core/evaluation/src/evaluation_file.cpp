#include <grasp/evaluation/evaluation_file.hpp>

#include <grasp/config/section.hpp>
#include <grasp/config/yaml_file.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace grasp::evaluation {

namespace fs = std::filesystem;
using config::Section;

namespace {

// [x, y, z, qx, qy, qz, qw], in metres; the quaternion is normalised. Required.
geometry::Pose pose(Section& section, const std::string& key) {
    const YAML::Node value = section.take(key);
    double v[7] = {};
    bool ok = value && value.IsSequence() && value.size() == 7;
    for (std::size_t i = 0; ok && i < 7; ++i) ok = config::parse_double(value[i], v[i]) && std::isfinite(v[i]);
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    if (!ok || !(q.norm() > 1e-9)) {
        section.error(value, key, "expected [x, y, z, qx, qy, qz, qw] with a quaternion that is not zero");
        return {};
    }
    return geometry::Pose{Eigen::Vector3d(v[0], v[1], v[2]), q.normalized()};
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
    const YAML::Node job = top.take("synthesis");
    const bool named_datasets = datasets && !datasets.IsNull(), named_job = job && !job.IsNull();
    if (named_datasets && named_job) {
        top.error(job, "synthesis", "give datasets or a synthesis job whose dataset is evaluated, not both");
    } else if (named_job && datasets_instead.empty()) {  // judging other datasets, the job is neither run nor read
        if (!job.IsScalar()) {
            top.error(job, "synthesis", "expected the path of a synthesis job");
        } else if (fs::path found = top.existing(job, "synthesis", job.Scalar()); !found.empty()) {
            e.synthesis = SynthesisSource{found, config::location_of(job, file)};
        }
    }
    if (!datasets_instead.empty()) {
        e.datasets = datasets_instead;
    } else if (named_job) {
        // the host makes the dataset
    } else if (!datasets || !datasets.IsSequence() || datasets.size() == 0) {
        top.error(datasets, "datasets", "expected a list of dataset files (or synthesis: a job to run and evaluate)");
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

    Section object = top.section("object");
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

    Section noise = top.section("pose_noise");
    e.randomisation.position_sigma_mm = noise.number("position_mm", 0.0, 0.0, 1000.0, "from 0 to 1000");
    e.randomisation.rotation_sigma_deg = noise.number("rotation_deg", 0.0, 0.0, 180.0, "from 0 to 180");
    noise.finish("position_mm, rotation_deg");

    Protocol& p = e.protocol;
    Section holding = top.section("holding");
    p.lift_m = holding.number("lift_m", p.lift_m, 0.0, 10.0, "from 0 to 10 m");
    p.hold_s = holding.number("hold_s", p.hold_s, 0.01, 600.0, "from 0.01 to 600 s");
    p.max_slip_mm = holding.number("max_slip_mm", p.max_slip_mm, 0.01, 1000.0, "from 0.01 to 1000 mm");
    holding.finish("lift_m, hold_s, max_slip_mm");
    Section handling = top.section("handling");
    p.rotation_deg = handling.number("rotation_deg", p.rotation_deg, 0.0, 180.0, "from 0 to 180");
    p.tug_g = handling.number("tug_g", p.tug_g, 0.0, 100.0, "from 0 to 100");
    p.tug_s = handling.number("tug_s", p.tug_s, 0.01, 60.0, "from 0.01 to 60 s");
    handling.finish("rotation_deg, tug_g, tug_s");
    Section approach = top.section("approach");
    p.approach_distance_m = approach.number("distance_m", p.approach_distance_m, 0.001, 1.0, "from 0.001 to 1 m");
    approach.finish("distance_m");
    p.handling = e.last_stage == Phase::handling;
    p.holding = e.last_stage >= Phase::holding;

    if (Section chosen = top.section("selection"); chosen.valid()) {
        SelectionRequest request;
        request.cascade = chosen.path("cascade", true);
        request.object_in_world = pose(chosen, "object_pose");
        request.tcp_in_world = pose(chosen, "tcp_pose");
        request.top = static_cast<std::size_t>(chosen.integer("top", 5, 1, 1000000));
        chosen.finish("cascade, object_pose, tcp_pose, top");
        e.selection = request;
    }

    const std::vector<fs::path> logs = top.files("trial_logs", "trial log files");

    top.finish(
        "datasets, synthesis, object, gripper, support, stages, trials, seed, epsilon_floor, max_candidates, friction, "
        "pose_noise, holding, handling, approach, trial_logs, selection");
    config::throw_in_file_order(diagnostics);
    for (const fs::path& log : logs) e.trial_logs.push_back(read_trial_log(log));  // each refuses with its own lines
    return e;
}

}  // namespace grasp::evaluation
