#include "suction_sampler.hpp"

#include <grasp/sdk/synthesis.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace suction {

namespace {

constexpr double standard_gravity = 9.80665;

// Directions spread evenly over the sphere (a Fibonacci lattice).
std::vector<Eigen::Vector3d> sphere_directions(int count) {
    std::vector<Eigen::Vector3d> directions;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / count;
        const double r = std::sqrt(1.0 - z * z);
        directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    return directions;
}

}  // namespace

Sampler::Sampler(std::vector<float> vertices, std::vector<uint32_t> triangles, Cup cup, Settings settings) :
    surface_(vertices, triangles),
    bvh_(std::move(vertices), std::move(triangles)),
    cup_(std::move(cup)),
    settings_(settings) {
    from_outside_ = 2.0 * surface_.bounds().sizes().norm() + cup_.approach_distance_m;
    if (settings_.gravity) {
        gravity_directions_.push_back(settings_.gravity->normalized());
    } else {
        gravity_directions_ = sphere_directions(256);
    }
}

double Sampler::holding_force() const {
    return 1000.0 * cup_.vacuum_kpa * std::numbers::pi * 0.25 * cup_.lip_length_m * cup_.lip_width_m;
}

Verdict Sampler::sample(std::mt19937_64& random, double min_quality, std::vector<Grasp>& grasps) const {
    const grasp::geometry::SurfacePoint at = surface_.sample(random);
    const double first_angle = std::uniform_real_distribution<double>(0.0, std::numbers::pi)(random);
    return grasps_at(at.point, at.normal, first_angle, min_quality, grasps);
}

Verdict Sampler::grasps_at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double first_angle,
                           double min_quality, std::vector<Grasp>& grasps) const {
    std::optional<double> share;  // the load does not depend on the lip's turn: computed once, when needed
    Verdict verdict = Verdict::no_seal;
    for (int k = 0; k < settings_.turns; ++k) {
        // An ellipse is the same turned by half a turn.
        const Eigen::Matrix3d r =
            grasp::sdk::frame_about_axis(-normal, first_angle + std::numbers::pi * k / settings_.turns);
        Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
        tcp.linear() = r;
        tcp.translation() = point;
        const std::optional<double> sealed = seal(tcp);
        if (!sealed) continue;
        if (body_collides(tcp)) {
            verdict = Verdict::collides;
            continue;
        }
        if (!share) share = load_share(point, normal) * settings_.safety_factor;
        if (!(*share <= 1.0)) return Verdict::too_heavy;
        const double quality = *sealed * (1.0 - *share);
        if (quality < min_quality) {
            if (verdict != Verdict::grasp) verdict = Verdict::below_quality;
            continue;
        }
        grasps.push_back({point, Eigen::Quaterniond(r).normalized(), *sealed, 1.0 - *share, quality});
        verdict = Verdict::grasp;
    }
    return verdict;
}

// Rays along the approach through the lip's outline: each must meet surface facing the cup, and the depths (with the
// centre's, 0) may spread by no more than the compliance. Returns 1 - spread / compliance.
std::optional<double> Sampler::seal(const Eigen::Isometry3d& tcp) const {
    const Eigen::Vector3d z = tcp.linear().col(2);
    double lowest = 0.0;
    double highest = 0.0;
    for (int k = 0; k < settings_.lip_points; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / settings_.lip_points;
        const Eigen::Vector3d on_lip(0.5 * cup_.lip_length_m * std::cos(angle),
                                     0.5 * cup_.lip_width_m * std::sin(angle), 0.0);
        const auto hit = bvh_.first_hit(tcp * on_lip - from_outside_ * z, z, 0.0, from_outside_ + cup_.compliance_m);
        if (!hit || hit->normal.dot(z) >= 0.0) return std::nullopt;  // over an edge or a hole, or inside the part
        const double depth = hit->distance - from_outside_;
        lowest = std::min(lowest, depth);
        highest = std::max(highest, depth);
        if (highest - lowest > cup_.compliance_m) return std::nullopt;
    }
    return 1.0 - (highest - lowest) / cup_.compliance_m;
}

// The cup's body behind the lip, and the approach line to the lip's centre, swept from outside the object.
bool Sampler::body_collides(const Eigen::Isometry3d& tcp) const {
    const Eigen::Vector3d z = tcp.linear().col(2);
    const double centre_clear = from_outside_ - cup_.compliance_m;
    if (bvh_.first_hit(tcp * Eigen::Vector3d(0, 0, -from_outside_), z, 0.0, centre_clear)) return true;
    const double body_clear = from_outside_ - cup_.cup_height_m;
    const int points = 16;
    for (int k = 0; k < points; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / points;
        const Eigen::Vector3d rim(cup_.body_radius_m * std::cos(angle), cup_.body_radius_m * std::sin(angle),
                                  -from_outside_);
        if (bvh_.first_hit(tcp * rim, z, 0.0, body_clear)) return true;
    }
    return false;
}

// The largest share of a capacity the object's weight uses, over the gravity directions considered: the vacuum's
// pull against pull-off, friction on the lip (μ times the lip's remaining load) against sliding, the lip's lever
// (its smaller semi-axis) against bending and, with friction, against twisting.
double Sampler::load_share(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) const {
    const double vacuum = holding_force();
    const double lever = 0.5 * std::min(cup_.lip_length_m, cup_.lip_width_m);
    const Eigen::Vector3d arm = surface_.centre_of_mass() - point;
    double worst = 0.0;
    for (const Eigen::Vector3d& down : gravity_directions_) {
        const Eigen::Vector3d weight = settings_.object_mass_kg * standard_gravity * down;
        const Eigen::Vector3d force = -weight;              // what the cup must apply at the point
        const Eigen::Vector3d torque = -arm.cross(weight);  // and about it
        const double pull = force.dot(normal);              // > 0: towards the cup
        const double lip_load = vacuum - std::max(pull, 0.0);
        if (!(lip_load > 0.0)) return std::numeric_limits<double>::infinity();
        const double sliding = (force - force.dot(normal) * normal).norm() / (cup_.friction * lip_load);
        const double bending = (torque - torque.dot(normal) * normal).norm() / (lever * lip_load);
        const double twisting = std::abs(torque.dot(normal)) / (cup_.friction * lever * lip_load);
        worst = std::max({worst, std::max(pull, 0.0) / vacuum, sliding, bending, twisting});
    }
    return worst;
}

}  // namespace suction
