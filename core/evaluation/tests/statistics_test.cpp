#include <grasp/evaluation/statistics.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using grasp::evaluation::draw_conditions;
using grasp::evaluation::Randomisation;
using grasp::evaluation::wilson_interval;

// Reference values computed apart from this code (k of n at z = 1.96; 0 of 10 gives 0.2775 in every table).
TEST(Statistics, TheWilsonIntervalMatchesItsClosedFormAndStaysInsideZeroToOne) {
    const auto none = wilson_interval(0, 10);
    EXPECT_DOUBLE_EQ(none.low, 0.0);
    EXPECT_NEAR(none.high, 0.27754, 1e-5) << "not zero-width at no successes, as the normal approximation is";
    const auto half = wilson_interval(5, 10);
    EXPECT_NEAR(half.low, 0.23659, 1e-5);
    EXPECT_NEAR(half.high, 0.76341, 1e-5);
    const auto all = wilson_interval(10, 10);
    EXPECT_NEAR(all.low, 0.72246, 1e-5);
    EXPECT_DOUBLE_EQ(all.high, 1.0);
    const auto many = wilson_interval(900, 1000);
    EXPECT_NEAR(many.low, 0.87985, 1e-5);
    EXPECT_NEAR(many.high, 0.91709, 1e-5);
    const auto nothing = wilson_interval(0, 0);
    EXPECT_EQ(nothing.low, 0.0);
    EXPECT_EQ(nothing.high, 1.0);
    EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
}

// Friction 0.2-1.2 (the default), σ 2 mm and 3°, mass 0.2-0.4 kg.
Randomisation spread() {
    Randomisation r;
    r.position_sigma_mm = 2.0;
    r.rotation_sigma_deg = 3.0;
    r.mass_low_kg = 0.2;
    r.mass_high_kg = 0.4;
    return r;
}

TEST(Statistics, ATrialsDrawsDependOnlyOnTheSeedTheCandidateAndTheTrial) {
    const Randomisation r = spread();
    const auto a = draw_conditions(r, 1, 7, 3);
    const auto again = draw_conditions(r, 1, 7, 3);
    EXPECT_EQ(a.friction, again.friction);
    EXPECT_EQ(a.mass_kg, again.mass_kg);
    EXPECT_EQ(a.pose_error.position, again.pose_error.position);
    EXPECT_NE(draw_conditions(r, 2, 7, 3).friction, a.friction);
    EXPECT_NE(draw_conditions(r, 1, 8, 3).friction, a.friction);
    EXPECT_NE(draw_conditions(r, 1, 7, 4).friction, a.friction);
    EXPECT_NE(draw_conditions(r, 1, 3, 7).friction, a.friction) << "candidate and trial are not interchangeable";
}

// Over many draws each quantity has the distribution docs/evaluation.md gives it.
TEST(Statistics, TheDrawsHaveTheirDistributions) {
    const Randomisation r = spread();
    const int n = 20000;
    double friction_sum = 0.0, friction_min = 10.0, friction_max = -1.0, mass_sum = 0.0;
    double x_sum = 0.0, x_squares = 0.0, angle_squares = 0.0;
    for (int i = 0; i < n; ++i) {
        const auto c = draw_conditions(r, 42, static_cast<std::uint64_t>(i % 100), static_cast<std::uint64_t>(i / 100));
        friction_sum += c.friction;
        friction_min = std::min(friction_min, c.friction);
        friction_max = std::max(friction_max, c.friction);
        mass_sum += c.mass_kg;
        const double x_mm = c.pose_error.position.x() * 1e3;
        x_sum += x_mm;
        x_squares += x_mm * x_mm;
        const double angle = Eigen::AngleAxisd(c.pose_error.orientation).angle() * 180.0 / M_PI;
        angle_squares += angle * angle;
    }
    EXPECT_NEAR(friction_sum / n, 0.7, 0.01);
    EXPECT_GE(friction_min, 0.2);
    EXPECT_LT(friction_max, 1.2);
    EXPECT_NEAR(mass_sum / n, 0.3, 0.003);
    EXPECT_NEAR(x_sum / n, 0.0, 0.05);
    EXPECT_NEAR(std::sqrt(x_squares / n), 2.0, 0.05);
    EXPECT_NEAR(std::sqrt(angle_squares / n), 3.0, 0.1);
}

}  // namespace
