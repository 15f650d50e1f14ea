// Holding trials (GHSR: approach, close, lift 0.1 m, hold 3 s; no handling) per second on one core, with the pinned
// physics recipe (docs/evaluation.md), against real time and against MuJoCo's default recipe (pyramidal cone, no
// noslip pass: cheaper, but it lets a pinch creep) in the same process. The object is a 40 × 60 × 60 mm box grasped
// from above by a 2F-85-sized gripper: the soup can and the bracket need convex parts, which are not built yet.
//   build/bin/trial_bench [TRIALS]
#include <grasp/evaluation/statistics.hpp>
#include <grasp/evaluation/trial.hpp>

#include <Eigen/Geometry>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace {

using namespace grasp::evaluation;
using Clock = std::chrono::steady_clock;

struct Figures {
    double trials_per_s = 0.0;
    double simulated_per_real = 0.0;
    int held = 0;
};

Figures run(const grasp::physics::Recipe& recipe, int trials) {
    TrialSetup setup;
    setup.object.box_half_extents = Eigen::Vector3d(0.02, 0.03, 0.03);
    setup.candidate_in_object = grasp::geometry::Pose{
        Eigen::Vector3d(0, 0, 0.01), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))};
    setup.recipe = recipe;
    setup.protocol.handling = false;
    Randomisation randomisation;
    randomisation.friction_low = 0.2;
    randomisation.friction_high = 1.2;
    randomisation.mass_low_kg = 0.1;
    randomisation.mass_high_kg = 0.5;
    randomisation.position_sigma_mm = 1.0;
    randomisation.rotation_sigma_deg = 1.0;
    const auto engine = grasp::physics::mujoco_engine();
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

}  // namespace

int main(int argc, char** argv) {
    const int trials = argc > 1 ? std::atoi(argv[1]) : 40;
    grasp::physics::Recipe defaults;
    defaults.elliptic_cone = false;
    defaults.impratio = 1.0;
    defaults.noslip_iterations = 0;
    const Figures pinned = run(grasp::physics::Recipe{}, trials);
    const Figures reference = run(defaults, trials);
    std::printf("%s, %d holding trials each (5.7 s simulated: approach, close, lift, 3 s hold)\n",
                grasp::physics::mujoco_engine()->name().c_str(), trials);
    std::printf("  pinned recipe:    %6.1f trials/s  %5.1f x real time  held %d\n", pinned.trials_per_s,
                pinned.simulated_per_real, pinned.held);
    std::printf("  MuJoCo defaults:  %6.1f trials/s  %5.1f x real time  held %d\n", reference.trials_per_s,
                reference.simulated_per_real, reference.held);
    std::printf("  pinned / defaults: %.2f (the cost of not creeping)\n", pinned.trials_per_s / reference.trials_per_s);
}
