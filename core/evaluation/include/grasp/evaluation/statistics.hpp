// Rates with their uncertainty, and the draws of randomised trials (docs/evaluation.md, "Randomised trials").
#pragma once

#include <grasp/evaluation/trial.hpp>

#include <cstdint>

namespace grasp::evaluation {

struct Interval {
    double low = 0.0;
    double high = 1.0;
};

// The Wilson score interval for `successes` of `trials` at z (1.96: 95 %). [0, 1] for no trials.
Interval wilson_interval(std::uint64_t successes, std::uint64_t trials, double z = 1.96);

struct Randomisation {
    double friction_low = 0.2, friction_high = 1.2;
    double position_sigma_mm = 0.0;
    double rotation_sigma_deg = 0.0;
    double mass_low_kg = 0.1, mass_high_kg = 0.1;
};

// The conditions of one trial, from the seed, the candidate's index and the trial's index alone: adding candidates
// or trials leaves every other trial's draws as they were.
Conditions draw_conditions(const Randomisation& randomisation, std::uint64_t seed, std::uint64_t candidate,
                           std::uint64_t trial);

}  // namespace grasp::evaluation
