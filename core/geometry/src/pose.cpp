#include <grasp/geometry/pose.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace grasp::geometry {

Pose Pose::from_isometry(const Eigen::Isometry3d& transform) {
    return {transform.translation(), Eigen::Quaterniond(transform.rotation()).normalized()};
}

Eigen::Isometry3d Pose::isometry() const {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.linear() = orientation.toRotationMatrix();
    transform.translation() = position;
    return transform;
}

Pose Pose::operator*(const Pose& other) const {
    return {position + orientation * other.position, (orientation * other.orientation).normalized()};
}

Pose Pose::inverse() const {
    const Eigen::Quaterniond inverse_orientation = orientation.conjugate();
    return {-(inverse_orientation * position), inverse_orientation};
}

ZyxAngles to_zyx(const Eigen::Quaterniond& orientation) {
    const Eigen::Matrix3d r = orientation.normalized().toRotationMatrix();
    // Clamp: rounding can push |r(2,0)| a hair past 1 at gimbal lock.
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    if (std::abs(r(2, 0)) < 1.0 - 1e-12) {
        return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
    }
    // Gimbal lock: only yaw − roll (or yaw + roll) is defined; put it all in yaw.
    return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
}

Eigen::Quaterniond from_zyx(const ZyxAngles& angles) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(angles.yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(angles.pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(angles.roll, Eigen::Vector3d::UnitX()));
}

double wrap_degrees(double degrees) {
    double wrapped = std::fmod(degrees, 360.0);
    if (wrapped <= -180.0) wrapped += 360.0;
    if (wrapped > 180.0) wrapped -= 360.0;
    return wrapped;
}

double degrees_to_radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
double radians_to_degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

grasp_pose to_abi(const Pose& pose) {
    return {{pose.position.x(), pose.position.y(), pose.position.z()},
            {pose.orientation.x(), pose.orientation.y(), pose.orientation.z(), pose.orientation.w()}};
}

Pose from_abi(const grasp_pose& pose) {
    return {Eigen::Vector3d(pose.position[0], pose.position[1], pose.position[2]),
            Eigen::Quaterniond(pose.orientation[3], pose.orientation[0], pose.orientation[1], pose.orientation[2])};
}

std::optional<Eigen::Quaterniond> unit_quaternion(const Eigen::Quaterniond& q) {
    const double norm = q.coeffs().stableNorm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return std::nullopt;
    // A quotient by its own norm is unit to within a few ulps; dividing again would move its last bits.
    if (std::abs(norm - 1.0) <= 4 * std::numeric_limits<double>::epsilon()) return q;
    return Eigen::Quaterniond(q.coeffs() / norm);
}

}  // namespace grasp::geometry
