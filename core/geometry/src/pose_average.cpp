#include "grasp/geometry/pose_average.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <stdexcept>

namespace grasp::geometry {

PoseAverage average_poses(const std::vector<Pose>& samples) {
    if (samples.empty()) throw std::invalid_argument("no pose samples to average");
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
    for (const Pose& s : samples) {
        position += s.position;
        const Eigen::Vector4d q = s.orientation.normalized().coeffs();
        scatter += q * q.transpose();
    }
    PoseAverage average;
    average.samples = samples.size();
    average.mean.position = position / static_cast<double>(samples.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(scatter);
    const Eigen::Vector4d principal = solver.eigenvectors().col(3);  // eigenvalues ascend
    average.mean.orientation = Eigen::Quaterniond(principal(3), principal(0), principal(1), principal(2)).normalized();
    for (const Pose& s : samples) {
        average.max_translation = std::max(average.max_translation, (s.position - average.mean.position).norm());
        average.max_rotation = std::max(average.max_rotation, average.mean.orientation.angularDistance(s.orientation));
    }
    return average;
}

}  // namespace grasp::geometry
