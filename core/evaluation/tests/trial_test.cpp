// The trial's phases on scenes whose outcome is known without a simulator: a box on a table, grasped from above by a
// parallel jaw or a suction cup.
#include <grasp/evaluation/trial.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace {

using namespace grasp::evaluation;
using grasp::geometry::Pose;

constexpr double gravity = 9.81;

// A 40 x 60 x 60 mm box resting on a table, and a 2F-85-sized gripper coming down on it, closing across its 40 mm
// (the TCP's x along the box's x, its approach z pointing down), the pads' centres 20 mm below the top face.
TrialSetup top_down(double mass_kg = 0.2) {
    TrialSetup setup;
    setup.object.box_half_extents = Eigen::Vector3d(0.02, 0.03, 0.03);
    setup.object.mass_kg = mass_kg;
    setup.candidate_in_object =
        Pose{Eigen::Vector3d(0, 0, 0.01), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))};
    return setup;
}

Conditions with(double friction, double mass_kg = 0.2) {
    Conditions conditions;
    conditions.friction = friction;
    conditions.mass_kg = mass_kg;
    return conditions;
}

TrialResult trial(const TrialSetup& setup, const Conditions& conditions) {
    return run_trial(*grasp::physics::mujoco_engine(), setup, conditions);
}

TEST(Trial, AGoodGraspFromAboveIsReachedHeldAndHandled) {
    const TrialResult result = trial(top_down(), with(0.8));
    EXPECT_STREQ(name_of(result.outcome), "SUCCESS");
    EXPECT_EQ(result.reached, Phase::handling);
    ASSERT_TRUE(result.hold_slip_mm && result.handling_slip_mm);
    EXPECT_LT(*result.hold_slip_mm, 1.0);
    EXPECT_LT(*result.handling_slip_mm, 5.0);
    EXPECT_LT(result.close_shift_mm, 2.0);
    EXPECT_FALSE(result.time_to_drop_s);
    EXPECT_DOUBLE_EQ(result.largest_tug_g, 1.0);
    EXPECT_GT(result.simulated_s, 10.0) << "approach, close, lift, 3 s hold, rotations and tugs";
}

TEST(Trial, APartWiderThanTheStrokeIsHitOnTheWayDown) {
    TrialSetup setup = top_down();
    setup.object.box_half_extents = Eigen::Vector3d(0.05, 0.03, 0.03);  // 100 mm against the 85 mm stroke
    const TrialResult result = trial(setup, with(0.8));
    EXPECT_STREQ(name_of(result.outcome), "COLLISION_ON_APPROACH");
    EXPECT_EQ(result.reached, Phase::reaching);
    EXPECT_EQ(phase_of(result.outcome), Phase::reaching);
}

TEST(Trial, AGraspAboveThePartClosesOnNothing) {
    TrialSetup setup = top_down();
    setup.candidate_in_object.position.z() = 0.13;
    EXPECT_STREQ(name_of(trial(setup, with(0.8)).outcome), "NO_CONTACT");
}

TEST(Trial, AGraspTooLowForTheTableHitsIt) {
    TrialSetup setup = top_down();
    setup.candidate_in_object.position.z() = -0.02;  // the pads' front edges 8.75 mm into the table
    EXPECT_STREQ(name_of(trial(setup, with(0.8)).outcome), "COLLISION_ON_APPROACH");
}

TEST(Trial, TooLittleFrictionSlipsOnTheLift) {
    // μ* = m g / 2F = 1 kg × g / 250 N = 0.039: at μ 0.03 the weight is more than the pads can carry.
    TrialSetup setup = top_down(1.0);
    const TrialResult result = trial(setup, with(0.03, 1.0));
    EXPECT_STREQ(name_of(result.outcome), "SLIPPED_ON_LIFT");
    EXPECT_EQ(result.reached, Phase::holding);
    ASSERT_TRUE(result.time_to_drop_s);
    EXPECT_LT(*result.time_to_drop_s, 1.5);
}

TEST(Trial, AGripThatCarriesTheWeightButNotATugDropsOnHandlingAndSaysHowMuchItTook) {
    TrialSetup setup = top_down(1.0);
    grasp::physics::ParallelJaw jaw;
    jaw.force_n = 20.0;
    setup.gripper = jaw;
    setup.protocol.tug_g = 3.0;
    const double limit = 1.0 * gravity / (2.0 * jaw.force_n);
    const TrialResult result = trial(setup, with(2.0 * limit, 1.0));  // twice what the weight needs, not 3 g
    EXPECT_STREQ(name_of(result.outcome), "DROPPED_ON_HANDLING");
    EXPECT_EQ(result.reached, Phase::handling);
    ASSERT_TRUE(result.hold_slip_mm);
    EXPECT_LT(*result.hold_slip_mm, 1.0) << "held still before handling";
    EXPECT_GT(result.largest_tug_g, 0.0);
    EXPECT_LT(result.largest_tug_g, 3.0);
}

TEST(Trial, AFloatingObjectIsHeldWithoutATable) {
    TrialSetup setup = top_down();
    setup.support = false;
    EXPECT_STREQ(name_of(trial(setup, with(0.8)).outcome), "SUCCESS");
}

TEST(Trial, ALocalisationErrorMovesThePartUnderTheFingers) {
    // The part is 25 mm off where it was thought to be along the jaw axis: one pad comes down on it.
    Conditions conditions = with(0.8);
    conditions.pose_error.position.x() = 0.025;
    EXPECT_STREQ(name_of(trial(top_down(), conditions).outcome), "COLLISION_ON_APPROACH");
    conditions.pose_error.position.x() = 0.005;  // within the open jaw: still grasped
    EXPECT_STREQ(name_of(trial(top_down(), conditions).outcome), "SUCCESS");
}

// The same box, a 20 mm cup at 60 kPa (18.8 N) coming down on its top face, the lip's centre `x` from the face's.
TrialSetup cup_from_above(double x = 0.0) {
    TrialSetup setup = top_down();
    setup.gripper = grasp::physics::SuctionCup{};
    setup.candidate_in_object.position = Eigen::Vector3d(x, 0, 0.03);
    return setup;
}

TEST(Trial, ACupOnAFaceSealsHoldsAndHandles) {
    const TrialResult result = trial(cup_from_above(), with(0.8));
    EXPECT_STREQ(name_of(result.outcome), "SUCCESS");
    ASSERT_TRUE(result.hold_slip_mm);
    EXPECT_LT(*result.hold_slip_mm, 1.0);
    EXPECT_DOUBLE_EQ(result.largest_tug_g, 1.0);
}

TEST(Trial, ACupHalfOverTheEdgeDoesNotSeal) {
    EXPECT_STREQ(name_of(trial(cup_from_above(0.02), with(0.8)).outcome), "NO_SEAL");
}

TEST(Trial, ACupAboveThePartTouchesNothing) {
    TrialSetup setup = cup_from_above();
    setup.candidate_in_object.position.z() = 0.05;  // 20 mm above the face, beyond the 3 mm compliance
    EXPECT_STREQ(name_of(trial(setup, with(0.8)).outcome), "NO_CONTACT");
}

TEST(Trial, APartHeavierThanTheVacuumCarriesIsLostOnTheLift) {
    // 18.8 N holds 1.92 kg: 2.5 kg comes off as the lift accelerates it.
    const TrialResult result = trial(cup_from_above(), with(0.8, 2.5));
    EXPECT_STREQ(name_of(result.outcome), "SLIPPED_ON_LIFT");
    ASSERT_TRUE(result.time_to_drop_s);
}

TEST(Trial, EveryOutcomeIsFoundByItsNameAndNothingElseIs) {
    for (int o = 0; o <= static_cast<int>(Outcome::success); ++o) {
        const auto outcome = static_cast<Outcome>(o);
        EXPECT_EQ(outcome_named(name_of(outcome)), outcome) << name_of(outcome);
    }
    EXPECT_FALSE(outcome_named("success"));
    EXPECT_FALSE(outcome_named(""));
}

TEST(Trial, AProtocolThatCannotRunIsRefused) {
    TrialSetup setup = top_down();
    setup.protocol.hold_s = 0.0;
    EXPECT_THROW(trial(setup, with(0.8)), std::invalid_argument);
}

}  // namespace
