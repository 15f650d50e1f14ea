// Holding trials (GHSR: approach, close, lift 0.1 m, hold 3 s; no handling) per second on one core, with the pinned
// physics recipe (docs/evaluation.md), against real time and against MuJoCo's default recipe (pyramidal cone, no
// noslip pass: cheaper, but it lets a pinch creep) in the same process. On a 40 × 60 × 60 mm box on a table, the
// support bracket (shipped; its convex parts) and the YCB tomato soup can (from ../shared/data when present), each
// floating as in the shipped evaluations and held by a 2F-85-sized gripper. For a mesh, the grasp is the first of a
// fixed grid that holds at μ 1 (found before the clock starts); the timed trials draw friction, mass and a 1 mm / 1°
// pose error. A trial that drops its part ends early, so "× real time" (simulated seconds per second) is the figure
// that does not flatter a weak grasp.
//   build/bin/trial_bench [TRIALS [CONFIGS [SHARED_DATA]]]
#include <grasp/evaluation/statistics.hpp>
#include <grasp/evaluation/trial.hpp>
#include <grasp/physics/convex_parts.hpp>
#include <grasp/scene/scene_files.hpp>

#include <Eigen/Geometry>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace {

using namespace grasp::evaluation;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct Figures {
    double trials_per_s = 0.0;
    double simulated_per_real = 0.0;
    int held = 0;
};

TrialSetup holding_setup(const grasp::physics::ObjectModel& object, const grasp::geometry::Pose& grasp) {
    TrialSetup setup;
    setup.object = object;
    setup.candidate_in_object = grasp;
    setup.support = false;
    setup.protocol.handling = false;
    return setup;
}

Figures run(const TrialSetup& pinned, const grasp::physics::Recipe& recipe, int trials) {
    TrialSetup setup = pinned;
    setup.recipe = recipe;
    Randomisation randomisation;
    randomisation.friction_low = 0.2;
    randomisation.friction_high = 1.2;
    randomisation.mass_low_kg = 0.1;
    randomisation.mass_high_kg = 0.5;
    randomisation.position_sigma_mm = 1.0;
    randomisation.rotation_sigma_deg = 1.0;
    const auto engine = grasp::physics::mujoco_engine();
    run_trial(*engine, setup, draw_conditions(randomisation, 1, 0, 0));  // compiles the scene: not a trial's cost
    Figures figures;
    double simulated = 0.0;
    const auto start = Clock::now();
    for (int i = 0; i < trials; ++i) {
        const TrialResult result =
            run_trial(*engine, setup, draw_conditions(randomisation, 1, 0, static_cast<std::uint64_t>(i)));
        simulated += result.simulated_s;
        figures.held += result.outcome == Outcome::success;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    figures.trials_per_s = trials / seconds;
    figures.simulated_per_real = simulated / seconds;
    return figures;
}

// The TCP pointing down (its approach, z, along the world's -z), turned `yaw_deg` about the vertical.
grasp::geometry::Pose from_above(const Eigen::Vector3d& position, double yaw_deg) {
    return {position, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                                         Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))};
}

// The first grasp of a grid that holds a 0.1 kg part at μ 1 with no pose error: approached from above or from one of
// the four sides of the part's box, closing along either axis across the approach, at 5 × 5 places over that face,
// the pads' centres 10 or 20 mm in from it.
std::optional<grasp::geometry::Pose> first_holding_grasp(const grasp::physics::ObjectModel& object) {
    Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
    for (const auto& part : object.parts) {
        for (const Eigen::Vector3d& v : part.vertices) {
            low = low.cwiseMin(v);
            high = high.cwiseMax(v);
        }
    }
    const auto engine = grasp::physics::mujoco_engine();
    Conditions sure;
    sure.friction = 1.0;
    sure.mass_kg = 0.1;
    const std::array<std::pair<int, double>, 5> approaches{{{2, -1}, {0, -1}, {0, 1}, {1, -1}, {1, 1}}};
    for (const double depth : {0.01, 0.02}) {
        for (const auto& [axis, sign] : approaches) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // the face's axes
            for (const int closing : {u, v}) {
                const Eigen::Vector3d z = sign * Eigen::Vector3d::Unit(axis), x = Eigen::Vector3d::Unit(closing);
                Eigen::Matrix3d rotation;
                rotation << x, z.cross(x), z;
                for (int i = 1; i <= 5; ++i) {
                    for (int j = 1; j <= 5; ++j) {
                        Eigen::Vector3d at;
                        at[u] = low[u] + (high[u] - low[u]) * i / 6.0;
                        at[v] = low[v] + (high[v] - low[v]) * j / 6.0;
                        at[axis] = sign < 0 ? high[axis] - depth : low[axis] + depth;
                        const TrialSetup setup =
                            holding_setup(object, grasp::geometry::Pose{at, Eigen::Quaterniond(rotation)});
                        if (run_trial(*engine, setup, sure).outcome == Outcome::success) {
                            return setup.candidate_in_object;
                        }
                    }
                }
            }
        }
    }
    return std::nullopt;
}

void report(const char* name, const TrialSetup& setup, int trials) {
    grasp::physics::Recipe defaults;
    defaults.elliptic_cone = false;
    defaults.impratio = 1.0;
    defaults.noslip_iterations = 0;
    const Figures pinned = run(setup, grasp::physics::Recipe{}, trials);
    const Figures reference = run(setup, defaults, trials);
    std::printf("%s, %d holding trials each\n", name, trials);
    std::printf("  pinned recipe:    %6.1f trials/s  %5.1f x real time  held %d\n", pinned.trials_per_s,
                pinned.simulated_per_real, pinned.held);
    std::printf("  MuJoCo defaults:  %6.1f trials/s  %5.1f x real time  held %d\n", reference.trials_per_s,
                reference.simulated_per_real, reference.held);
    std::printf("  pinned / defaults: %.2f trials/s, %.2f x real time (the cost of not creeping)\n",
                pinned.trials_per_s / reference.trials_per_s, pinned.simulated_per_real / reference.simulated_per_real);
}

void report_mesh(const char* name, const fs::path& file, double scale, int trials) {
    const grasp::scene::Mesh mesh = grasp::scene::read_mesh(file, scale);
    grasp::physics::ObjectModel object;
    object.parts = grasp::physics::convex_parts(mesh.vertices, mesh.triangles, grasp::physics::Decomposition{});
    const auto grasp = first_holding_grasp(object);
    if (!grasp) {
        std::printf("%s: no grasp of the grid holds; not measured\n", name);
        return;
    }
    char title[160];
    std::snprintf(title, sizeof title, "%s (%zu triangles, %zu convex parts)", name, mesh.triangles.size() / 3,
                  object.parts.size());
    report(title, holding_setup(object, *grasp), trials);
}

}  // namespace

int main(int argc, char** argv) {
    const int trials = argc > 1 ? std::atoi(argv[1]) : 40;
    const fs::path configs = argc > 2 ? argv[2] : "configs";
    const fs::path shared = argc > 3 ? argv[3] : "../shared/data";
    std::printf("%s; a holding trial is 5.7 s simulated (approach, close, lift, 3 s hold), less when it drops\n\n",
                grasp::physics::mujoco_engine()->name().c_str());
    grasp::physics::ObjectModel box;
    box.box_half_extents = Eigen::Vector3d(0.02, 0.03, 0.03);
    TrialSetup on_table = holding_setup(box, from_above(Eigen::Vector3d(0, 0, 0.01), 0.0));
    on_table.support = true;  // as this benchmark has measured the box from its start (docs/performance.md)
    report("40 x 60 x 60 mm box on a table", on_table, trials);
    report_mesh("support bracket", configs / "scenes/support_bracket_table/support_bracket.stl", 0.1, trials);
    const fs::path can = shared / "meshes/ycb/005_tomato_soup_can_textured.obj";
    if (fs::exists(can)) {
        report_mesh("YCB tomato soup can", can, 1.0, trials);
    } else {
        std::printf("(%s is not here: the soup can is skipped)\n", can.c_str());
    }
}
