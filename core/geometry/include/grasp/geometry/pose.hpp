// The one pose type: position in metres and a unit quaternion, with the ZYX (yaw-pitch-roll) convention of
// docs/domain.md §1 and conversion to and from the C ABI's grasp_pose.
#pragma once

#include <grasp/plugin_api/views.h>

#include <Eigen/Geometry>

#include <optional>

namespace grasp::geometry {

struct Pose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

    static Pose identity() { return {}; }
    static Pose from_isometry(const Eigen::Isometry3d& transform);
    Eigen::Isometry3d isometry() const;

    // this ∘ other: `other` expressed in this pose's frame, composed into this pose's parent.
    Pose operator*(const Pose& other) const;
    Pose inverse() const;
};

// The rotation `q` stands for, as a unit quaternion: divided by its norm (stableNorm, so that [1e200, 1e200, 0, 0]
// keeps its direction), and returned bit for bit when it is unit already to rounding, so that reading back what
// was written changes nothing. nullopt for a zero or non-finite quaternion.
std::optional<Eigen::Quaterniond> unit_quaternion(const Eigen::Quaterniond& q);

// Tait–Bryan ZYX angles in radians: R = Rz(yaw) · Ry(pitch) · Rx(roll).
struct ZyxAngles {
    double roll = 0.0;
    double pitch = 0.0;
    double yaw = 0.0;
};

ZyxAngles to_zyx(const Eigen::Quaterniond& orientation);
Eigen::Quaterniond from_zyx(const ZyxAngles& angles);

// Wraps an angle difference into (-180, 180] degrees.
double wrap_degrees(double degrees);

double degrees_to_radians(double degrees);
double radians_to_degrees(double radians);

grasp_pose to_abi(const Pose& pose);
Pose from_abi(const grasp_pose& pose);

}  // namespace grasp::geometry
