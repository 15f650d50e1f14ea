#include <grasp/dataset/sample_candidates.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace grasp;
using namespace grasp::dataset;

namespace {

CandidateSampling two_finger() {
    CandidateSampling sampling;
    sampling.prototype.method_type = 2;
    sampling.prototype.gripper_type = 1;
    sampling.prototype.gripper_parameters = {100, 0.05, 0.024, 0.012, 0.024, 3};
    sampling.prototype.dofs = {0.012};
    sampling.prototype.parent_frame_id = "object";
    return sampling;
}

TEST(SampleCandidates, ASeedGivesTheSameCandidatesAndOthersDiffer) {
    const auto a = sample_candidates(50, 7, two_finger());
    const auto b = sample_candidates(50, 7, two_finger());
    const auto c = sample_candidates(50, 8, two_finger());
    ASSERT_EQ(a.size(), 50u);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].id, "candidate_" + std::to_string(i));
        EXPECT_EQ(a[i].pose.position, b[i].pose.position);
        EXPECT_EQ(a[i].pose.orientation.coeffs(), b[i].pose.orientation.coeffs());
    }
    EXPECT_NE(a[0].pose.position, c[0].pose.position);
}

TEST(SampleCandidates, EachCandidateIsThePrototypeAtAPoseInTheBox) {
    CandidateSampling sampling = two_finger();
    sampling.low = {-0.1, 0.2, 0.0};
    sampling.high = {0.1, 0.3, 0.05};
    for (const Candidate& c : sample_candidates(500, 3, sampling)) {
        EXPECT_EQ(c.method_type, 2);
        EXPECT_EQ(c.gripper_type, 1);
        EXPECT_EQ(c.gripper_parameters, sampling.prototype.gripper_parameters);
        EXPECT_EQ(c.dofs, sampling.prototype.dofs);
        EXPECT_EQ(c.parent_frame_id, "object");
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_GE(c.pose.position[axis], sampling.low[axis]);
            EXPECT_LE(c.pose.position[axis], sampling.high[axis]);
        }
        EXPECT_NEAR(c.pose.orientation.norm(), 1.0, 1e-12);
    }
}

// Uniform over rotations: the tool's approach (z) is as likely to point anywhere, so its mean is near zero and as
// many point up as down.
TEST(SampleCandidates, OrientationsCoverAllRotationsUnlessFromAbove) {
    const auto any = sample_candidates(4000, 5, two_finger());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int down = 0;
    for (const Candidate& c : any) {
        const Eigen::Vector3d z = c.pose.orientation * Eigen::Vector3d::UnitZ();
        mean += z / static_cast<double>(any.size());
        down += z.z() < 0 ? 1 : 0;
    }
    EXPECT_LT(mean.norm(), 0.06);
    EXPECT_NEAR(down, 2000, 150);

    CandidateSampling above = two_finger();
    above.from_above_max_tilt_deg = 40;
    double steepest = 0;
    for (const Candidate& c : sample_candidates(4000, 5, above)) {
        const Eigen::Vector3d z = c.pose.orientation * Eigen::Vector3d::UnitZ();
        steepest = std::max(steepest, std::acos(std::clamp(-z.z(), -1.0, 1.0)) * 180 / M_PI);
    }
    // Tilted about x and y by up to 40° each: never more than the two together, and some come near that.
    EXPECT_LE(steepest, 57.0);
    EXPECT_GT(steepest, 45.0);
}

TEST(SampleCandidates, DemonstrationsComeAsGroupsOfNoisyCopiesOfOneGrasp) {
    CandidateSampling sampling = two_finger();
    sampling.copies_per_grasp = 20;
    const auto candidates = sample_candidates(200, 9, sampling);
    for (std::size_t group = 0; group < 10; ++group) {
        const Candidate& first = candidates[group * 20];
        for (std::size_t i = 1; i < 20; ++i) {
            const Candidate& copy = candidates[group * 20 + i];
            EXPECT_LT((copy.pose.position - first.pose.position).norm(), 0.02) << copy.id;  // 1.5 mm σ per axis
            EXPECT_LT(copy.pose.orientation.angularDistance(first.pose.orientation) * 180 / M_PI, 25.0) << copy.id;
            EXPECT_GT((copy.pose.position - first.pose.position).norm(), 0.0) << copy.id << " is moved";
        }
    }
    EXPECT_GT((candidates[20].pose.position - candidates[0].pose.position).norm(), 0.02) << "groups are apart";
}

}  // namespace
