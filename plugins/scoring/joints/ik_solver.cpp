#include "ik_solver.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <random>

namespace grasp::joints {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Clock = std::chrono::steady_clock;

constexpr double damping_floor = 1e-9;  // ε of λ = E + ε: keeps the normal equations regular at singularities
constexpr int patience = 8;             // iterations without a 1 % improvement before an attempt is abandoned

double wrap_angle(double angle) {
    angle = std::remainder(angle, 2.0 * M_PI);  // [-π, π]
    return angle <= -M_PI ? angle + 2.0 * M_PI : angle;
}

// Bounded joints are clamped; unbounded ones are left free during the iterations and wrapped at the end.
void project(Eigen::VectorXd& q, const std::vector<JointLimits>& limits) {
    for (std::size_t i = 0; i < limits.size(); ++i) {
        if (limits[i].bounded)
            q(static_cast<Eigen::Index>(i)) =
                std::clamp(q(static_cast<Eigen::Index>(i)), limits[i].lower, limits[i].upper);
    }
}

// A restart point: uniform over each joint's range, or over one turn for wide and unbounded joints (a wider draw
// only repeats configurations).
Eigen::VectorXd random_configuration(const std::vector<JointLimits>& limits, std::mt19937_64& random) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(limits.size()));
    for (std::size_t i = 0; i < limits.size(); ++i) {
        const double low = limits[i].bounded ? std::max(limits[i].lower, -M_PI) : -M_PI;
        const double high = limits[i].bounded ? std::min(limits[i].upper, M_PI) : M_PI;
        q(static_cast<Eigen::Index>(i)) =
            low < high ? std::uniform_real_distribution<double>(low, high)(random) : limits[i].lower;
    }
    return q;
}

KDL::Frame to_kdl(const Eigen::Isometry3d& pose) {
    KDL::Frame frame;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) frame.M(r, c) = pose.linear()(r, c);
        frame.p(r) = pose.translation()(r);
    }
    return frame;
}

}  // namespace

Vector6 pose_error(const Eigen::Isometry3d& current, const Eigen::Isometry3d& target) {
    Vector6 error;
    error.head<3>() = target.translation() - current.translation();
    const Eigen::AngleAxisd rotation(target.linear() * current.linear().transpose());
    error.tail<3>() = rotation.angle() * rotation.axis();
    return error;
}

IkSolver::IkSolver(const KinematicChain& chain, IkOptions options) : chain_(chain), options_(options) {}

Eigen::VectorXd IkSolver::middle() const {
    Eigen::VectorXd q(static_cast<Eigen::Index>(chain_.dof()));
    for (std::size_t i = 0; i < chain_.dof(); ++i) {
        const JointLimits& limit = chain_.limits()[i];
        q(static_cast<Eigen::Index>(i)) = limit.bounded ? (limit.lower + limit.upper) / 2.0 : 0.0;
    }
    return q;
}

bool IkSolver::within_tolerance(const Vector6& error) const {
    return error.head<3>().norm() <= options_.position_tolerance &&
           error.tail<3>().norm() <= options_.orientation_tolerance;
}

bool IkSolver::verified(const Eigen::VectorXd& q, const Eigen::Isometry3d& target) const {
    KDL::ChainFkSolverPos_recursive fk(chain_.kdl());
    KDL::JntArray joints(static_cast<unsigned>(chain_.dof()));
    for (std::size_t i = 0; i < chain_.dof(); ++i) joints(static_cast<unsigned>(i)) = q(static_cast<Eigen::Index>(i));
    KDL::Frame reached;
    if (fk.JntToCart(joints, reached) < 0) return false;
    const KDL::Twist difference = KDL::diff(reached, to_kdl(target));
    // A little slack over the solver's own tolerance: the two FKs round differently.
    return difference.vel.Norm() <= 2.0 * options_.position_tolerance &&
           difference.rot.Norm() <= 2.0 * options_.orientation_tolerance;
}

IkResult IkSolver::solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed, uint64_t random_seed) const {
    IkResult result;
    std::mt19937_64 random(random_seed);
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(options_.timeout);
    const auto n = static_cast<Eigen::Index>(chain_.dof());
    KinematicChain::Jacobian jacobian(6, n);
    Eigen::MatrixXd normal(n, n);
    Eigen::VectorXd q = seed;
    for (int attempt = 0; attempt <= options_.restarts; ++attempt) {
        if (attempt > 0) {
            if (Clock::now() >= deadline) {
                result.cut_short = true;
                break;
            }
            q = random_configuration(chain_.limits(), random);
        }
        project(q, chain_.limits());
        ++result.attempts;
        double best = std::numeric_limits<double>::infinity();
        int stalled = 0;
        for (int iteration = 0; iteration < options_.iterations_per_attempt; ++iteration) {
            ++result.iterations;
            const Eigen::Isometry3d reached = chain_.forward(q, jacobian);
            const Vector6 error = pose_error(reached, target);
            if (within_tolerance(error)) {
                Eigen::VectorXd solution = q;
                for (std::size_t i = 0; i < chain_.dof(); ++i) {
                    if (!chain_.limits()[i].bounded)
                        solution(static_cast<Eigen::Index>(i)) = wrap_angle(solution(static_cast<Eigen::Index>(i)));
                }
                if (verified(solution, target)) {
                    result.solution = std::move(solution);
                    return result;
                }
                break;  // the two kinematics disagree here: try elsewhere
            }
            const double energy = 0.5 * error.squaredNorm();
            if (energy < 0.99 * best) {
                best = energy;
                stalled = 0;
            } else if (++stalled >= patience) {
                break;
            }
            normal.noalias() = jacobian.transpose() * jacobian;
            normal.diagonal().array() += energy + damping_floor;
            q += normal.ldlt().solve(jacobian.transpose() * error);
            project(q, chain_.limits());
        }
    }
    return result;
}

}  // namespace grasp::joints
