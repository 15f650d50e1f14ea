// One physics trial of one grasp candidate through the phases of docs/evaluation.md: reaching (approach and close),
// holding (lift and hold) and handling (rotations and tugs). It ends in one outcome code, the first failure met, and
// the continuous figures a report plots. Written against core/physics' engine interface only.
#pragma once

#include <grasp/geometry/pose.hpp>
#include <grasp/physics/simulation.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace grasp::evaluation {

enum class Phase { prediction, reaching, holding, handling };

enum class Outcome {
    not_force_closure,
    below_epsilon_floor,
    outside_stroke,
    vacuum_below_load,
    collision_on_approach,
    no_contact,
    one_pad,
    no_seal,
    unstable_close,
    slipped_on_lift,
    dropped_on_hold,
    dropped_on_handling,
    success,
};

const char* name_of(Outcome outcome);  // as docs/evaluation.md writes it: COLLISION_ON_APPROACH, ...
const char* name_of(Phase phase);      // prediction, reaching, holding, handling
std::optional<Outcome> outcome_named(std::string_view name);  // the inverse of name_of; none for an unknown name
Phase phase_of(Outcome outcome);                              // the phase whose failure it is (success: handling)

// The protocol's settings (docs/evaluation.md, "The four rates").
struct Protocol {
    double approach_distance_m = 0.10;  // the pre-grasp pose, backed off along the candidate's approach axis (z)
    double approach_speed_mps = 0.10;
    double close_s = 0.5;
    double max_close_shift_mm = 10.0;
    double lift_m = 0.10;
    double lift_speed_mps = 0.10;
    double hold_s = 3.0;
    double max_slip_mm = 5.0;
    bool holding = true;   // false: the trial ends once the gripper has closed (the reaching stage alone)
    bool handling = true;  // false: it ends after the hold
    double rotation_deg = 30.0;
    double rotation_speed_dps = 90.0;
    double tug_g = 1.0;  // the tug's force in multiples of the object's weight
    double tug_s = 0.5;
};

// What one trial draws: the surfaces' friction, where the object really is against where it was thought to be (a
// localisation error, in the object's frame), and its mass.
struct Conditions {
    double friction = 0.8;
    geometry::Pose pose_error;
    double mass_kg = 0.1;
};

struct TrialSetup {
    physics::ObjectModel object;                // its mass is replaced by the conditions'
    geometry::Pose object_in_world;             // where the object is thought to be; it rests on the support there
    geometry::Pose candidate_in_object;         // the grasp: the TCP in the object's frame
    std::optional<double> pre_grasp_opening_m;  // a jaw's pre-grasp width, from the candidate; else it opens fully
    physics::Gripper gripper;
    bool support = true;  // a table under the object; without one it floats, gravity off until the grasp is closed
    physics::Recipe recipe;
    Protocol protocol;
};

struct TrialResult {
    Outcome outcome = Outcome::success;
    Phase reached = Phase::reaching;         // the last phase entered
    double close_shift_mm = 0.0;             // how far closing pushed the object
    std::optional<double> lift_slip_mm;      // the object's travel in the hand's frame by the end of the lift
    std::optional<double> hold_slip_mm;      // ... of the hold
    std::optional<double> handling_slip_mm;  // ... of the handling
    std::optional<double> time_to_drop_s;    // from the lift's start, when it was dropped
    double largest_tug_g = 0.0;              // the largest tug survived
    double simulated_s = 0.0;
};

TrialResult run_trial(const physics::Engine& engine, const TrialSetup& setup, const Conditions& conditions);

}  // namespace grasp::evaluation
