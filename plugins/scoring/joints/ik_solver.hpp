// Inverse kinematics for a KinematicChain: Levenberg–Marquardt with the damping of Sugihara (2011), λ = E + ε
// (E is half the squared pose error), so steps are Gauss–Newton near a solution and cautious far from one. Joint
// limits are enforced by projection; a stalled attempt restarts from a random configuration. KDL's LMA solver costs
// ~6 µs per iteration here, this one well under 1 µs, and it gives up on an attempt after a few iterations without
// progress instead of burning its whole budget.
#pragma once

#include "kinematic_chain.hpp"

#include <chrono>
#include <cstdint>
#include <optional>

namespace grasp::joints {

struct IkOptions {
    double position_tolerance = 1e-5;     // metres
    double orientation_tolerance = 1e-5;  // radians
    int iterations_per_attempt = 80;
    int restarts = 10;  // random restarts after the first attempt ("insist")
    // A safety cap for the whole solve, not its budget: the work is bounded by the iterations and restarts, so the
    // answer does not depend on the machine's load unless this cuts a solve short (IkResult::cut_short).
    std::chrono::duration<double> timeout{1.0};
};

struct IkResult {
    std::optional<Eigen::VectorXd> solution;  // within the limits and verified with KDL's forward kinematics
    int attempts = 0;
    int iterations = 0;
    bool cut_short = false;  // the timeout ended the solve before its restarts did
};

class IkSolver {
public:
    IkSolver(const KinematicChain& chain, IkOptions options);

    // Solves for `target` (the chain end in the start frame) from `seed`; random restarts are drawn from a generator
    // seeded with `random_seed`, so the same call always gives the same answer (unless the safety cap cuts it short,
    // which the result says).
    IkResult solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed, uint64_t random_seed) const;

    // Where a solve starts when nothing better is known: the middle of each joint's range (0 when unbounded).
    Eigen::VectorXd middle() const;

private:
    bool within_tolerance(const Eigen::Matrix<double, 6, 1>& error) const;
    bool verified(const Eigen::VectorXd& q, const Eigen::Isometry3d& target) const;

    const KinematicChain& chain_;
    IkOptions options_;
};

// The pose error (position; rotation vector), in the start frame, from `current` to `target`.
Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& current, const Eigen::Isometry3d& target);

}  // namespace grasp::joints
