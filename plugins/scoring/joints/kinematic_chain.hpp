// A serial chain from a URDF (urdfdom + kdl_parser), with forward kinematics and the geometric Jacobian on Eigen.
// KDL gives the structure and stays as the reference: the chain's own FK is tested against KDL's, and every IK
// solution is checked with KDL's FK before it is accepted.
#pragma once

#include <Eigen/Geometry>
#include <kdl/chain.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace grasp::joints {

struct JointLimits {
    double lower = 0.0, upper = 0.0;
    bool bounded = true;  // false for continuous joints
};

class KinematicChain {
public:
    using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

    // The chain from link `start` to link `end` of the URDF `file`. Throws std::runtime_error naming the file and
    // the links (with the links that exist) when something is wrong.
    static KinematicChain from_urdf(const std::filesystem::path& file, const std::string& start,
                                    const std::string& end);
    // From a KDL chain and one limit per joint (tests and the reference).
    KinematicChain(KDL::Chain chain, std::vector<JointLimits> limits);

    std::size_t dof() const { return limits_.size(); }
    const std::vector<JointLimits>& limits() const { return limits_; }
    const KDL::Chain& kdl() const { return kdl_; }

    // The chain end in the chain start's frame.
    Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
    // The same, with the Jacobian of the end's twist (linear; angular) in the start frame.
    Eigen::Isometry3d forward(const Eigen::VectorXd& q, Jacobian& jacobian) const;

private:
    struct Joint {
        Eigen::Isometry3d before;  // fixed transform from the previous joint's moving frame to this joint's frame
        Eigen::Vector3d axis;      // unit, in this joint's frame, which the joint turns about (or slides along)
        bool prismatic = false;
    };

    KDL::Chain kdl_;
    std::vector<JointLimits> limits_;
    std::vector<Joint> joints_;
    Eigen::Isometry3d after_ = Eigen::Isometry3d::Identity();  // from the last joint's moving frame to the end
};

}  // namespace grasp::joints
