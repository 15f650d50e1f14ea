#include <grasp/evaluation/trial.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace grasp::evaluation {

namespace {

constexpr double gravity = 9.81;
constexpr double check_every_s = 0.01;  // how often a held object is looked at

using geometry::Pose;

Pose translated(const Pose& pose, const Eigen::Vector3d& in_pose_frame) {
    return pose * Pose{in_pose_frame, Eigen::Quaterniond::Identity()};
}

// The eight corners of a box of these half extents about `centre`.
std::array<Eigen::Vector3d, 8> box_corners(const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
    std::array<Eigen::Vector3d, 8> corners;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
        corners[static_cast<std::size_t>(corner)] = centre + sign.cwiseProduct(half);
    }
    return corners;
}

double lowest_z(const physics::ObjectModel& object, const Pose& pose) {
    double lowest = std::numeric_limits<double>::infinity();
    const Eigen::Isometry3d transform = pose.isometry();
    if (object.box_half_extents) {
        for (const Eigen::Vector3d& corner : box_corners(Eigen::Vector3d::Zero(), *object.box_half_extents)) {
            lowest = std::min(lowest, (transform * corner).z());
        }
    }
    for (const physics::ConvexPart& part : object.parts) {
        for (const Eigen::Vector3d& v : part.vertices) lowest = std::min(lowest, (transform * v).z());
    }
    return lowest;
}

// Whether the palm reaches below the support's plane at this TCP. Written when the hand was a mocap body, whose palm
// MuJoCo never collides with the fixed support; the welded hand's palm is in the contact list now, so this is a
// second, exact check beside it, kept until dropping it is measured not to change any outcome.
bool palm_below(const physics::ParallelJaw& jaw, const Pose& tcp, double height) {
    const Eigen::Isometry3d transform = tcp.isometry();
    for (const sdk::GripperBox& box : sdk::boxes_of(jaw)) {
        if (box.opens != 0) continue;
        const Eigen::Vector3d centre(box.centre[0], box.centre[1], box.centre[2]);
        for (const Eigen::Vector3d& corner :
             box_corners(centre, Eigen::Vector3d(box.size[0], box.size[1], box.size[2]) / 2.0)) {
            if ((transform * corner).z() < height) return true;
        }
    }
    return false;
}

void check(const Protocol& p) {
    const std::array<double, 9> positive{p.approach_speed_mps,
                                         p.close_s,
                                         p.lift_speed_mps,
                                         p.hold_s,
                                         p.max_slip_mm,
                                         p.rotation_speed_dps,
                                         p.tug_s,
                                         p.max_close_shift_mm,
                                         p.approach_distance_m};
    for (const double value : positive) {
        if (!(value > 0.0 && std::isfinite(value))) {
            throw std::invalid_argument("the protocol's speeds, durations, distance and limits must be positive");
        }
    }
    if (!(p.lift_m >= 0.0 && p.rotation_deg >= 0.0 && p.tug_g >= 0.0)) {
        throw std::invalid_argument("the protocol's lift, rotation and tug must not be negative");
    }
}

class Trial {
public:
    Trial(const physics::Engine& engine, const TrialSetup& setup, const Conditions& conditions) :
        setup_(setup), mass_(conditions.mass_kg) {
        check(setup.protocol);
        physics::Scene scene;
        scene.object = setup.object;
        scene.object.mass_kg = conditions.mass_kg;
        scene.object_in_world = setup.object_in_world * conditions.pose_error;  // where it really is
        scene.gripper = setup.gripper;
        grasp_ = setup.object_in_world * setup.candidate_in_object;  // where it is thought to be
        scene.hand_in_world = translated(grasp_, {0, 0, -setup.protocol.approach_distance_m});
        scene.friction = conditions.friction;
        scene.opening_m = setup.pre_grasp_opening_m;
        if (setup.support) support_ = lowest_z(setup.object, scene.object_in_world);
        jaw_ = std::get_if<physics::ParallelJaw>(&setup.gripper);
        cup_ = std::get_if<physics::SuctionCup>(&setup.gripper);
        scene.support_height_m = support_;
        scene.recipe = setup.recipe;
        simulation_ = engine.create(scene);
        simulation_->set_gravity(setup.support);  // a floating object waits for the grasp
    }

    TrialResult run() {
        TrialResult result;
        if (!reach(result) || !setup_.protocol.holding || !hold(result)) return finish(result);
        if (setup_.protocol.handling) handle(result);
        return finish(result);
    }

private:
    TrialResult& finish(TrialResult& result) {
        result.simulated_s = simulation_->time();
        return result;
    }

    bool fail(TrialResult& result, Outcome outcome) {
        result.outcome = outcome;
        return false;
    }

    bool reach(TrialResult& result) {
        const Protocol& p = setup_.protocol;
        result.reached = Phase::reaching;
        const Pose start = translated(grasp_, {0, 0, -p.approach_distance_m});
        hand_ = start;
        simulation_->step(0.2);  // the object settles on its support
        const auto approach = [&](double s) { return translated(start, {0, 0, s * p.approach_distance_m}); };
        // A cup's lip meets the surface as it arrives, and may: only the pads, the palm, the bellows or the mount
        // touching is a collision.
        const auto clear = [&] {
            const physics::Contacts c = simulation_->contacts();
            return !(c.left_pad || c.right_pad || c.palm_on_object || c.gripper_on_support ||
                     (jaw_ && support_ && palm_below(*jaw_, hand_, *support_)));
        };
        // A cup's vacuum is on as it comes down, as a cell runs it: the lip takes hold the moment it arrives, where a
        // cup switched on after arriving has pushed a floating part away by then.
        if (cup_) simulation_->grip(cup_->holding_force_n());
        if (!move(approach, p.approach_distance_m / p.approach_speed_mps, dt(), clear)) {
            return fail(result, Outcome::collision_on_approach);
        }
        const Eigen::Vector3d before = simulation_->object_pose().position;
        simulation_->grip(jaw_ ? jaw_->force_n : cup_->holding_force_n());
        // A convex mesh's contact with a pad comes and goes from one step to the next while it holds: the pads
        // (or the lip's segments) count as touching when they touched in the closing's last 50 ms.
        const double settle = std::min(p.close_s, 0.05);
        simulation_->step(p.close_s - settle);
        physics::Contacts c;
        for (long i = 0, steps = std::max(1L, std::lround(settle / dt())); i < steps; ++i) {
            simulation_->step(dt());
            const physics::Contacts now = simulation_->contacts();
            c.left_pad |= now.left_pad;
            c.right_pad |= now.right_pad;
            c.lip_segments_on_object = std::max(c.lip_segments_on_object, now.lip_segments_on_object);
        }
        result.close_shift_mm = (simulation_->object_pose().position - before).norm() * 1e3;
        if (jaw_) {
            if (!c.left_pad && !c.right_pad) return fail(result, Outcome::no_contact);
            if (!c.left_pad || !c.right_pad) return fail(result, Outcome::one_pad);
        } else {  // a lip open anywhere leaks: the vacuum holds only when the whole ring is on the surface
            if (c.lip_segments_on_object == 0) return fail(result, Outcome::no_contact);
            if (c.lip_segments_on_object < cup_->lip_segments) return fail(result, Outcome::no_seal);
        }
        if (result.close_shift_mm > p.max_close_shift_mm) return fail(result, Outcome::unstable_close);
        simulation_->set_gravity(true);
        held_at_ = in_hand();
        return true;
    }

    bool hold(TrialResult& result) {
        const Protocol& p = setup_.protocol;
        result.reached = Phase::holding;
        lift_start_ = simulation_->time();
        const auto lift = [&](double s) { return translated_in_world(grasp_, {0, 0, s * p.lift_m}); };
        const auto held = [&] { return still_held(result); };
        if (!move(lift, p.lift_m / p.lift_speed_mps, check_every_s, held)) {
            return fail(result, Outcome::slipped_on_lift);
        }
        result.lift_slip_mm = slip_mm();
        const Pose lifted = hand_;
        if (!move([&](double) { return lifted; }, p.hold_s, check_every_s, held)) {
            return fail(result, Outcome::dropped_on_hold);
        }
        result.hold_slip_mm = slip_mm();
        return true;
    }

    void handle(TrialResult& result) {
        const Protocol& p = setup_.protocol;
        result.reached = Phase::handling;
        const Pose lifted = hand_;
        const auto held = [&] { return still_held(result); };
        for (int axis = 0; axis < 3; ++axis) {
            // out to +rotation, through zero to -rotation, and back to zero
            double from = 0.0;
            for (const double to : {p.rotation_deg, -p.rotation_deg, 0.0}) {
                const auto turn = [&, from, to](double s) {
                    const double degrees = from + (to - from) * s;
                    return lifted *
                           Pose{Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(
                                                             degrees * M_PI / 180.0, Eigen::Vector3d::Unit(axis)))};
                };
                if (!move(turn, std::abs(to - from) / p.rotation_speed_dps, check_every_s, held)) {
                    fail(result, Outcome::dropped_on_handling);
                    return;
                }
                from = to;
            }
        }
        // Tugs of up to tug_g × the weight, ramped so that the largest one survived is a figure, not a flag.
        const std::array<Eigen::Vector3d, 5> directions{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 2, 1),
                                                        Eigen::Vector3d(0, -2, 1), Eigen::Vector3d(2, 0, 1),
                                                        Eigen::Vector3d(-2, 0, 1)};
        const long steps = std::max(1L, std::lround(p.tug_s / check_every_s));
        for (const Eigen::Vector3d& direction : directions) {
            for (long i = 1; i <= steps; ++i) {
                const double g = p.tug_g * static_cast<double>(i) / static_cast<double>(steps);
                simulation_->push_object(direction.normalized() * g * mass_ * gravity);
                simulation_->step(check_every_s);
                if (!still_held(result)) {
                    simulation_->push_object(Eigen::Vector3d::Zero());
                    result.largest_tug_g = g - p.tug_g / static_cast<double>(steps);
                    fail(result, Outcome::dropped_on_handling);
                    return;
                }
            }
            simulation_->push_object(Eigen::Vector3d::Zero());
        }
        result.largest_tug_g = p.tug_g;
        result.handling_slip_mm = slip_mm();
    }

    static Pose translated_in_world(const Pose& pose, const Eigen::Vector3d& in_world) {
        return Pose{pose.position + in_world, pose.orientation};
    }

    // Moves the hand along `path` (from s = 0 to 1, eased so that it starts and stops at rest, as an arm does) over
    // `seconds`, a physics step at a time; `ok` is asked every `check_s` and at the end. False when it said no.
    template <typename Path, typename Check>
    bool move(const Path& path, double seconds, double check_s, const Check& ok) {
        const long steps = std::max(1L, std::lround(seconds / dt()));
        const long every = std::max(1L, std::lround(check_s / dt()));
        for (long i = 1; i <= steps; ++i) {
            const double t = static_cast<double>(i) / static_cast<double>(steps);
            hand_ = path(t * t * (3.0 - 2.0 * t));
            simulation_->move_hand(hand_);
            simulation_->step(dt());
            if ((i % every == 0 || i == steps) && !ok()) return false;
        }
        return true;
    }

    // False once the object has slipped past the limit in the hand, or a cup's lip has come off the surface somewhere
    // (the vacuum leaks there); then the time to drop is noted. A jaw's grasp is judged by the slip alone: a dropped
    // part is past the limit within tens of milliseconds, while a mesh's pad contacts flicker from step to step as it
    // is held. A lip's segments count within the compliance, which does not flicker.
    bool still_held(TrialResult& result) {
        const bool sealed = !cup_ || simulation_->contacts().lip_segments_on_object == cup_->lip_segments;
        if (sealed && slip_mm() <= setup_.protocol.max_slip_mm) return true;
        result.time_to_drop_s = simulation_->time() - lift_start_;
        return false;
    }

    Pose in_hand() const { return simulation_->hand_pose().inverse() * simulation_->object_pose(); }
    double slip_mm() const { return (in_hand().position - held_at_.position).norm() * 1e3; }
    double dt() const { return setup_.recipe.timestep_s; }

    const TrialSetup& setup_;
    const physics::ParallelJaw* jaw_ = nullptr;  // one of the two
    const physics::SuctionCup* cup_ = nullptr;
    double mass_;
    Pose grasp_;
    Pose hand_;  // where the hand is put
    Pose held_at_;
    std::optional<double> support_;
    double lift_start_ = 0.0;
    std::unique_ptr<physics::Simulation> simulation_;
};

}  // namespace

TrialResult run_trial(const physics::Engine& engine, const TrialSetup& setup, const Conditions& conditions) {
    return Trial(engine, setup, conditions).run();
}

const char* name_of(Outcome outcome) {
    switch (outcome) {
    case Outcome::not_force_closure:
        return "NOT_FORCE_CLOSURE";
    case Outcome::below_epsilon_floor:
        return "BELOW_EPSILON_FLOOR";
    case Outcome::outside_stroke:
        return "OUTSIDE_STROKE";
    case Outcome::vacuum_below_load:
        return "VACUUM_BELOW_LOAD";
    case Outcome::collision_on_approach:
        return "COLLISION_ON_APPROACH";
    case Outcome::no_contact:
        return "NO_CONTACT";
    case Outcome::one_pad:
        return "ONE_PAD";
    case Outcome::no_seal:
        return "NO_SEAL";
    case Outcome::unstable_close:
        return "UNSTABLE_CLOSE";
    case Outcome::slipped_on_lift:
        return "SLIPPED_ON_LIFT";
    case Outcome::dropped_on_hold:
        return "DROPPED_ON_HOLD";
    case Outcome::dropped_on_handling:
        return "DROPPED_ON_HANDLING";
    case Outcome::success:
        return "SUCCESS";
    }
    return "UNKNOWN";
}

const char* name_of(Phase phase) {
    switch (phase) {
    case Phase::prediction:
        return "prediction";
    case Phase::reaching:
        return "reaching";
    case Phase::holding:
        return "holding";
    case Phase::handling:
        return "handling";
    }
    return "unknown";
}

std::optional<Outcome> outcome_named(std::string_view name) {
    for (int o = 0; o <= static_cast<int>(Outcome::success); ++o) {
        if (name == name_of(static_cast<Outcome>(o))) return static_cast<Outcome>(o);
    }
    return std::nullopt;
}

Phase phase_of(Outcome outcome) {
    switch (outcome) {
    case Outcome::not_force_closure:
    case Outcome::below_epsilon_floor:
    case Outcome::outside_stroke:
    case Outcome::vacuum_below_load:
        return Phase::prediction;
    case Outcome::collision_on_approach:
    case Outcome::no_contact:
    case Outcome::one_pad:
    case Outcome::no_seal:
    case Outcome::unstable_close:
        return Phase::reaching;
    case Outcome::slipped_on_lift:
    case Outcome::dropped_on_hold:
        return Phase::holding;
    case Outcome::dropped_on_handling:
    case Outcome::success:
        return Phase::handling;
    }
    return Phase::handling;
}

}  // namespace grasp::evaluation
