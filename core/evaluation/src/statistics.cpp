#include <grasp/evaluation/statistics.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace grasp::evaluation {

namespace {

// SplitMix64: a whole stream from one 64-bit state. The draws are made here rather than with <random>'s
// distributions, whose algorithms each standard library chooses: a seed must give the same trials everywhere.
class Stream {
public:
    explicit Stream(std::uint64_t state) : state_(state) {}

    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double low, double high) { return low + (high - low) * uniform(); }
    double normal() {                      // Box–Muller
        const double u = 1.0 - uniform();  // (0, 1]
        return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * uniform());
    }

private:
    std::uint64_t state_;
};

}  // namespace

Interval wilson_interval(std::uint64_t successes, std::uint64_t trials, double z) {
    if (successes > trials) throw std::invalid_argument("more successes than trials");
    if (trials == 0) return {0.0, 1.0};
    const double n = static_cast<double>(trials), k = static_cast<double>(successes), z2 = z * z;
    const double centre = (k + z2 / 2.0) / (n + z2);
    const double half = z * std::sqrt(k * (n - k) / n + z2 / 4.0) / (n + z2);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Conditions draw_conditions(const Randomisation& r, std::uint64_t seed, std::uint64_t candidate, std::uint64_t trial) {
    const std::uint64_t for_candidate = Stream(Stream(seed).next() ^ candidate).next();
    Stream stream(Stream(for_candidate ^ trial).next());
    Conditions conditions;
    conditions.friction = stream.uniform(r.friction_low, r.friction_high);
    conditions.mass_kg = stream.uniform(r.mass_low_kg, r.mass_high_kg);
    const Eigen::Vector3d offset(stream.normal(), stream.normal(), stream.normal());
    conditions.pose_error.position = offset * r.position_sigma_mm * 1e-3;
    Eigen::Vector3d axis(stream.normal(), stream.normal(), stream.normal());
    if (axis.norm() < 1e-12) axis = Eigen::Vector3d::UnitZ();
    const double angle = stream.normal() * r.rotation_sigma_deg * M_PI / 180.0;
    conditions.pose_error.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
    return conditions;
}

}  // namespace grasp::evaluation
