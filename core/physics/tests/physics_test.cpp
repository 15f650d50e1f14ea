// The physics recipe against the analytic answer (docs/evaluation.md, "The physics recipe"): a pinch holds when
// friction can carry the weight, drops when it cannot, and does not creep in between; a suction cup holds a load up
// to its vacuum × area.
#include <grasp/physics/simulation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <variant>

namespace {

using grasp::physics::ConvexPart;
using grasp::physics::ParallelJaw;
using grasp::physics::Scene;
using grasp::physics::SuctionCup;

constexpr double gravity = 9.81;

// A 40 x 60 x 60 mm box floating between the open pads of a 2F-85-sized gripper, no support. The jaw axis is x and
// the approach horizontal (the hand turned about x), so a slipping box slides along the pads' width, away from the
// palm, and nothing but friction holds it.
Scene pinch(double friction, double force_n, double mass_kg) {
    Scene scene;
    scene.hand_in_world.orientation = Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX());
    scene.object.box_half_extents = Eigen::Vector3d(0.02, 0.03, 0.03);
    scene.object.mass_kg = mass_kg;
    ParallelJaw jaw;
    jaw.force_n = force_n;
    scene.gripper = jaw;
    scene.friction = friction;
    return scene;
}

// A cup facing down (its z towards the object) with its lip on the top face of a 60 mm cube, no support.
Scene cup_on_box(double vacuum_pa, double lip_radius_m, double mass_kg) {
    Scene scene;
    SuctionCup cup;
    cup.vacuum_pa = vacuum_pa;
    cup.lip_radius_m = lip_radius_m;
    cup.body_radius_m = 0.8 * lip_radius_m;
    scene.gripper = cup;
    scene.hand_in_world.orientation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
    scene.hand_in_world.position = Eigen::Vector3d(0, 0, 0.03);
    scene.object.box_half_extents = Eigen::Vector3d(0.03, 0.03, 0.03);
    scene.object.mass_kg = mass_kg;
    return scene;
}

double full_grip(const Scene& scene) {
    if (const auto* cup = std::get_if<SuctionCup>(&scene.gripper)) return cup->holding_force_n();
    return std::get<ParallelJaw>(scene.gripper).force_n;
}

struct Hold {
    double slip_mm = 0.0;  // how far the object moved in the hand's frame while held under gravity
    bool both_pads = false;
    int lip_segments = 0;
};

// Closes on the object without gravity, then turns gravity on and waits `seconds`.
Hold hold(const Scene& scene, double seconds = 3.0) {
    auto simulation = grasp::physics::mujoco_engine()->create(scene);
    simulation->set_gravity(false);
    simulation->grip(full_grip(scene));
    simulation->step(0.5);
    const auto in_hand = [&] { return simulation->hand_pose().inverse() * simulation->object_pose(); };
    const Eigen::Vector3d start = in_hand().position;
    simulation->set_gravity(true);
    simulation->step(seconds);
    const auto contacts = simulation->contacts();
    return {(in_hand().position - start).norm() * 1e3, contacts.left_pad && contacts.right_pad,
            contacts.lip_segments_on_object};
}

TEST(Physics, APinchedBoxUnderGravityForThreeSecondsSlipsLessThanHalfAMillimetre) {
    const Hold pinned = hold(pinch(0.5, 10.0, 0.5));  // twice the friction the weight needs
    EXPECT_TRUE(pinned.both_pads);
    EXPECT_LT(std::abs(pinned.slip_mm), 0.5);
    // The bound tells recipes apart: MuJoCo's defaults (pyramidal cone, no noslip pass) creep through the same grip.
    Scene defaults = pinch(0.5, 10.0, 0.5);
    defaults.recipe.elliptic_cone = false;
    defaults.recipe.impratio = 1.0;
    defaults.recipe.noslip_iterations = 0;
    EXPECT_GT(hold(defaults).slip_mm, 0.5);
}

// Two pads squeezing with F carry at most 2 μ F: held at 1.1 μ*, dropped at 0.9 μ*, μ* = m g / 2F.
TEST(Physics, APinchHoldsJustAboveTheCoulombLimitAndDropsJustBelowIt) {
    struct Case {
        double force_n, mass_kg;
    };
    for (const Case c : {Case{10.0, 0.5}, Case{50.0, 0.5}, Case{20.0, 2.0}, Case{125.0, 1.0}, Case{40.0, 0.1}}) {
        const double limit = c.mass_kg * gravity / (2.0 * c.force_n);
        const Hold above = hold(pinch(1.1 * limit, c.force_n, c.mass_kg));
        const Hold below = hold(pinch(0.9 * limit, c.force_n, c.mass_kg));
        EXPECT_LT(std::abs(above.slip_mm), 0.5) << "F " << c.force_n << " N, m " << c.mass_kg << " kg, μ* " << limit;
        EXPECT_TRUE(above.both_pads);
        EXPECT_GT(below.slip_mm, 100.0) << "F " << c.force_n << " N, m " << c.mass_kg << " kg, μ* " << limit;
        EXPECT_FALSE(below.both_pads);
    }
}

// An object given as convex parts (a mesh's decomposition) weighs what it is given, whatever its volume.
// A cup's lip pulls with at most vacuum × π r²: the same cup holds a part 10 % lighter than that load and drops one
// 10 % heavier, over vacuums and lip sizes.
TEST(Physics, ACupHoldsALoadBelowVacuumTimesAreaAndDropsOneAbove) {
    struct Case {
        double vacuum_pa, lip_radius_m;
    };
    for (const Case c : {Case{60000, 0.010}, Case{20000, 0.010}, Case{60000, 0.020}, Case{80000, 0.005}}) {
        const double limit_kg = c.vacuum_pa * M_PI * c.lip_radius_m * c.lip_radius_m / gravity;
        const Hold lighter = hold(cup_on_box(c.vacuum_pa, c.lip_radius_m, 0.9 * limit_kg));
        const Hold heavier = hold(cup_on_box(c.vacuum_pa, c.lip_radius_m, 1.1 * limit_kg));
        EXPECT_LT(lighter.slip_mm, 0.5) << c.vacuum_pa << " Pa, r " << c.lip_radius_m << " m, " << limit_kg << " kg";
        EXPECT_EQ(lighter.lip_segments, SuctionCup{}.lip_segments) << "the whole lip on the face";
        EXPECT_GT(heavier.slip_mm, 100.0) << c.vacuum_pa << " Pa, r " << c.lip_radius_m << " m, " << limit_kg << " kg";
        EXPECT_EQ(heavier.lip_segments, 0);
    }
}

// The lip's ring resists a moment as a real lip does: a part held off its centre (the cup 20 mm from the face's
// centre) under its weight stays put, where a disc's single contact point would let it swing.
TEST(Physics, ACupHoldsAPartOffItsCentreWithoutSwinging) {
    Scene scene = cup_on_box(60000, 0.010, 0.5);
    scene.hand_in_world.position.x() = 0.02;
    const Hold held = hold(scene);
    EXPECT_LT(held.slip_mm, 1.0);
    EXPECT_EQ(held.lip_segments, SuctionCup{}.lip_segments);
}

TEST(Physics, AConvexPartWeighsTheObjectsMassAndIsHeldAsTheBoxItSpans) {
    Scene scene = pinch(1.0, 10.0, 0.5);
    scene.object.box_half_extents.reset();
    ConvexPart cube;
    for (const double x : {-0.02, 0.02})
        for (const double y : {-0.03, 0.03})
            for (const double z : {-0.03, 0.03}) cube.vertices.emplace_back(x, y, z);
    scene.object.parts = {cube};
    const double limit = 0.5 * gravity / (2.0 * 10.0);
    scene.friction = 1.1 * limit;
    EXPECT_LT(std::abs(hold(scene).slip_mm), 0.5);
    scene.friction = 0.9 * limit;
    EXPECT_GT(hold(scene).slip_mm, 100.0);
}

TEST(Physics, ContactsSayWhatTouchesWhat) {
    Scene scene = pinch(0.8, 20.0, 0.2);
    scene.support_height_m = -0.03;          // the box rests on it
    scene.hand_in_world.position.z() = 0.2;  // well above the box, then around it
    auto simulation = grasp::physics::mujoco_engine()->create(scene);
    simulation->step(0.2);
    auto contacts = simulation->contacts();
    EXPECT_TRUE(contacts.object_on_support);
    EXPECT_FALSE(contacts.left_pad || contacts.right_pad || contacts.palm_on_object || contacts.gripper_on_support);
    EXPECT_NEAR(simulation->opening_m(), std::get<ParallelJaw>(scene.gripper).stroke_max_m, 1e-6)
        << "an idle gripper stays open";

    simulation->move_hand(grasp::geometry::Pose{Eigen::Vector3d::Zero(), scene.hand_in_world.orientation});
    simulation->grip(20.0);
    simulation->step(0.5);
    contacts = simulation->contacts();
    EXPECT_TRUE(contacts.left_pad && contacts.right_pad);
    EXPECT_NEAR(simulation->opening_m(), 0.04, 1e-3) << "closed on the 40 mm box";
    EXPECT_NEAR(simulation->time(), 0.7, 1e-9);

    simulation->move_hand(grasp::geometry::Pose{Eigen::Vector3d(0, 0, -0.03), scene.hand_in_world.orientation});
    simulation->step(0.05);
    EXPECT_TRUE(simulation->contacts().gripper_on_support) << "the pads pushed into the table";
}

// A gripper pre-shaped to a candidate's pre-grasp width starts there, does not open past it, and still closes.
TEST(Physics, FingersStartAtTheirOpeningAndCloseFromIt) {
    Scene scene = pinch(0.8, 20.0, 0.2);
    scene.hand_in_world.position.z() = 0.2;
    scene.opening_m = 0.05;
    auto simulation = grasp::physics::mujoco_engine()->create(scene);
    EXPECT_NEAR(simulation->opening_m(), 0.05, 1e-9);
    simulation->grip(-20.0);
    simulation->step(0.3);
    EXPECT_NEAR(simulation->opening_m(), 0.05, 5e-4) << "opened past its pre-grasp width (a stop gives 0.3 mm at 20 N)";
    simulation->grip(20.0);
    simulation->step(0.5);
    EXPECT_LT(simulation->opening_m(), 0.01) << "closed on nothing";

    // Around the 40 mm box, 1.5 mm clear of each side: the pads stop on it. (A start set through the joints'
    // reference, qpos0, read as the opening but left the fingers fully open, and they stopped on their limits.)
    scene.hand_in_world.position.z() = 0.0;
    scene.opening_m = 0.043;
    simulation = grasp::physics::mujoco_engine()->create(scene);
    simulation->set_gravity(false);
    simulation->grip(20.0);
    simulation->step(0.3);
    const auto contacts = simulation->contacts();
    EXPECT_TRUE(contacts.left_pad && contacts.right_pad);
    EXPECT_NEAR(simulation->opening_m(), 0.04, 1e-3);
}

TEST(Physics, AScenesThatCannotBeBuiltAreRefusedWithTheReason) {
    const auto engine = grasp::physics::mujoco_engine();
    EXPECT_NE(engine->name().find("MuJoCo 2."), std::string::npos) << engine->name();
    const auto refusal = [&](const Scene& scene) {
        try {
            engine->create(scene);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refusal(pinch(0.5, 10.0, 0.0)), "the object's mass is not positive");
    EXPECT_EQ(refusal(pinch(0.0, 10.0, 0.5)), "the friction coefficient is not positive");
    Scene flat = pinch(0.5, 10.0, 0.5);
    flat.object.box_half_extents.reset();
    flat.object.parts = {ConvexPart{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}}};
    EXPECT_EQ(refusal(flat), "a convex part is flat or not finite: its points span no volume");
    Scene soft = pinch(0.5, 10.0, 0.5);
    soft.recipe.contact_time_constant_s = soft.recipe.timestep_s;
    EXPECT_EQ(refusal(soft), "the recipe's contact time constant must be at least two timesteps");
}

}  // namespace
