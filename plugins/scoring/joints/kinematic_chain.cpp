#include "kinematic_chain.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <stdexcept>

namespace grasp::joints {

namespace {

Eigen::Isometry3d to_eigen(const KDL::Frame& frame) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) out.linear()(r, c) = frame.M(r, c);
        out.translation()(r) = frame.p(r);
    }
    return out;
}

Eigen::Isometry3d translation(const KDL::Vector& v) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.translation() = Eigen::Vector3d(v.x(), v.y(), v.z());
    return out;
}

bool moves(const KDL::Joint& joint) { return joint.getType() != KDL::Joint::Fixed; }
bool slides(const KDL::Joint& joint) {
    const auto type = joint.getType();
    return type == KDL::Joint::TransAxis || type == KDL::Joint::TransX || type == KDL::Joint::TransY ||
           type == KDL::Joint::TransZ;
}

std::string link_names(const KDL::Tree& tree) {
    std::string names;
    for (const auto& [name, element] : tree.getSegments()) names += (names.empty() ? "" : ", ") + name;
    return names;
}

}  // namespace

KinematicChain KinematicChain::from_urdf(const std::filesystem::path& file, const std::string& start,
                                         const std::string& end) {
    const std::string where = file.string() + ": ";
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file.string());
    if (!model) throw std::runtime_error(where + "not a readable URDF (urdfdom could not parse it)");
    KDL::Tree tree;
    if (!kdl_parser::treeFromUrdfModel(*model, tree))
        throw std::runtime_error(where + "kdl_parser could not build a tree");
    KDL::Chain chain;
    if (!tree.getChain(start, end, chain)) {
        throw std::runtime_error(where + "no chain from '" + start + "' to '" + end + "' (links: " + link_names(tree) +
                                 ")");
    }
    std::vector<JointLimits> limits;
    for (const KDL::Segment& segment : chain.segments) {
        if (!moves(segment.getJoint())) continue;
        const urdf::JointConstSharedPtr joint = model->getJoint(segment.getJoint().getName());
        JointLimits limit;
        if (!joint || joint->type == urdf::Joint::CONTINUOUS || !joint->limits) {
            limit.bounded = false;
        } else {
            limit.lower = joint->limits->lower;
            limit.upper = joint->limits->upper;
            if (!(limit.lower <= limit.upper))
                throw std::runtime_error(where + "joint '" + joint->name + "' has lower > upper");
        }
        limits.push_back(limit);
    }
    if (limits.empty())
        throw std::runtime_error(where + "the chain from '" + start + "' to '" + end + "' has no moving joint");
    return KinematicChain(std::move(chain), std::move(limits));
}

KinematicChain::KinematicChain(KDL::Chain chain, std::vector<JointLimits> limits) :
    kdl_(std::move(chain)), limits_(std::move(limits)) {
    if (kdl_.getNrOfJoints() != limits_.size()) throw std::runtime_error("one joint limit per moving joint is needed");
    // KDL: segment pose(q) = joint.pose(q) * f_tip with f_tip = joint.pose(0)^-1 * FrameToTip, and joint.pose(q) =
    // Trans(origin) * Rot(axis, q) (or * Trans(axis q)). Fold every fixed transform into the joint frames.
    Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
    for (const KDL::Segment& segment : kdl_.segments) {
        const KDL::Joint& joint = segment.getJoint();
        const Eigen::Isometry3d tip = to_eigen(joint.pose(0.0).Inverse() * segment.getFrameToTip());
        if (!moves(joint)) {
            pending = pending * to_eigen(segment.getFrameToTip());
            continue;
        }
        const KDL::Vector axis = joint.JointAxis();
        Joint j;
        j.axis = Eigen::Vector3d(axis.x(), axis.y(), axis.z()).normalized();
        j.prismatic = slides(joint);
        j.before = pending * translation(joint.JointOrigin());
        pending = tip;
        joints_.push_back(j);
    }
    after_ = pending;
    // A joint scale or offset other than KDL's defaults would make this chain disagree with KDL: refuse it.
    KDL::ChainFkSolverPos_recursive reference(kdl_);
    for (double probe : {0.0, 0.37, -1.1}) {
        Eigen::VectorXd q(static_cast<Eigen::Index>(dof()));
        KDL::JntArray kq(static_cast<unsigned>(dof()));
        for (std::size_t i = 0; i < dof(); ++i)
            q(static_cast<Eigen::Index>(i)) = kq(static_cast<unsigned>(i)) = probe * (1.0 + 0.1 * i);
        KDL::Frame expected;
        reference.JntToCart(kq, expected);
        if (!forward(q).isApprox(to_eigen(expected), 1e-9)) {
            throw std::runtime_error("the chain's kinematics disagree with KDL's (a joint scale or offset?)");
        }
    }
}

Eigen::Isometry3d KinematicChain::forward(const Eigen::VectorXd& q) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const Joint& j = joints_[i];
        pose = pose * j.before;
        const double value = q(static_cast<Eigen::Index>(i));
        if (j.prismatic) {
            pose.translation() += pose.linear() * (j.axis * value);
        } else {
            pose.linear() = pose.linear() * Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
        }
    }
    return pose * after_;
}

Eigen::Isometry3d KinematicChain::forward(const Eigen::VectorXd& q, Jacobian& jacobian) const {
    jacobian.resize(6, static_cast<Eigen::Index>(dof()));
    std::vector<Eigen::Vector3d> axes(dof()), points(dof());
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const Joint& j = joints_[i];
        pose = pose * j.before;
        axes[i] = pose.linear() * j.axis;
        points[i] = pose.translation();
        const double value = q(static_cast<Eigen::Index>(i));
        if (j.prismatic) {
            pose.translation() += axes[i] * value;
        } else {
            pose.linear() = pose.linear() * Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
        }
    }
    pose = pose * after_;
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const auto column = static_cast<Eigen::Index>(i);
        if (joints_[i].prismatic) {
            jacobian.col(column) << axes[i], Eigen::Vector3d::Zero();
        } else {
            jacobian.col(column) << axes[i].cross(pose.translation() - points[i]), axes[i];
        }
    }
    return pose;
}

}  // namespace grasp::joints
