#include "antipodal_sampler.hpp"

#include <grasp/sdk/synthesis.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace antipodal {

namespace {

// Equally spaced offsets across a section `size` wide, the outermost just inside its edges.
std::vector<double> grid(double size, int count) {
    if (count <= 1) return {0.0};
    std::vector<double> offsets;
    const double span = size * (1.0 - 1e-3);
    for (int i = 0; i < count; ++i) offsets.push_back(-0.5 * span + span * i / (count - 1));
    return offsets;
}

}  // namespace

Sampler::Sampler(std::vector<float> vertices, std::vector<uint32_t> triangles, ParallelJaw gripper, Settings settings) :
    surface_(vertices, triangles),
    bvh_(std::move(vertices), std::move(triangles)),
    gripper_(std::move(gripper)),
    settings_(settings) {
    frame_.centre_of_mass = surface_.centre_of_mass();
    frame_.characteristic_length_m =
        settings_.torque_scale_m > 0.0 ? settings_.torque_scale_m : std::max(surface_.radius(), 1e-6);
    // Twice the diagonal: every approach ray starts outside the bounds whatever the grasp pose on the object.
    approach_length_ = 2.0 * surface_.bounds().sizes().norm() + gripper_.finger_length_m;
    const int n = std::max(settings_.collision_grid, 1);
    closing_rays_ = {grid(gripper_.finger_width_m, n), grid(gripper_.pad_length_m, n)};
}

Verdict Sampler::sample(std::mt19937_64& random, double min_quality, std::vector<Grasp>& grasps,
                        Evaluation& evaluation) const {
    const grasp::geometry::SurfacePoint at = surface_.sample(random);
    const double first_angle = std::uniform_real_distribution<double>(0.0, 2.0 * std::numbers::pi)(random);
    return grasps_at(at.point, at.normal, first_angle, min_quality, grasps, evaluation);
}

Verdict Sampler::grasps_at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double first_angle,
                           double min_quality, std::vector<Grasp>& grasps, Evaluation& evaluation) const {
    auto verdict = [&](Verdict v) {
        evaluation.verdicts.push_back(v);
        return v;
    };
    const Eigen::Vector3d axis = -normal;  // from this finger's contact towards the other's
    const auto partner = bvh_.first_hit(point, axis, 1e-7);
    if (!partner || partner->normal.dot(axis) <= 0.0) return verdict(Verdict::no_partner);
    const double width = partner->distance;
    if (width + 2.0 * settings_.clearance_m > gripper_.stroke_max_m) return verdict(Verdict::too_wide);
    if (width < std::max(gripper_.stroke_min_m, gripper_.min_width_threshold_m)) return verdict(Verdict::too_narrow);
    const grasp::quality::Contact near{point, normal};
    const grasp::quality::Contact far{point + width * axis, partner->normal};
    if (!grasp::quality::antipodal(near, far, settings_.contact.friction)) return verdict(Verdict::not_antipodal);
    ++evaluation.pairs;
    const double epsilon =
        settings_.epsilon_from_hull
            ? grasp::quality::evaluate(grasp::quality::primitive_wrenches({near, far}, settings_.contact, frame_))
                  .epsilon
            : grasp::quality::two_contact_epsilon(near, far, settings_.contact, frame_);
    if (!(epsilon > 0.0)) return verdict(Verdict::no_closure);
    const double quality = settings_.robust_samples > 0 ? grasp::quality::probability_of_force_closure(
                                                              {near, far}, settings_.contact, frame_,
                                                              [&] {
                                                                  grasp::quality::Noise noise = settings_.noise;
                                                                  noise.samples = settings_.robust_samples;
                                                                  return noise;
                                                              }())
                                                        : epsilon;
    if (quality < min_quality) return verdict(Verdict::below_quality);

    const double pre_grasp = std::min(gripper_.stroke_max_m, std::max(width * gripper_.approach_width_multiplier,
                                                                      width + 2.0 * settings_.clearance_m));
    const double release = std::min(gripper_.stroke_max_m, width * gripper_.release_width_multiplier);
    const Eigen::Vector3d centre = point + 0.5 * width * axis;
    const std::size_t before = grasps.size();
    for (int k = 0; k < settings_.approach_samples; ++k) {
        const double angle = first_angle + 2.0 * std::numbers::pi * k / settings_.approach_samples;
        // The approach turns about the grasp axis: a perpendicular of a frame about that axis.
        const Eigen::Vector3d approach = grasp::sdk::frame_about_axis(axis, angle).col(1);
        Eigen::Matrix3d r;
        r.col(0) = axis;
        r.col(1) = approach.cross(axis);
        r.col(2) = approach;
        Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
        tcp.linear() = r;
        tcp.translation() = centre;
        ++evaluation.approaches;
        if (collides(tcp, pre_grasp, width)) continue;
        grasps.push_back({centre, Eigen::Quaterniond(r).normalized(), width, pre_grasp, release, epsilon, quality});
    }
    return verdict(grasps.size() > before ? Verdict::grasp : Verdict::collides);
}

bool Sampler::path_hits(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double length) const {
    return length > 0.0 && bvh_.first_hit(origin, direction, 0.0, length).has_value();
}

// The fingers open at the pre-grasp width and the palm, each swept in a straight line from outside the object's
// bounds to the grasp pose (the wrist behind the palm follows the same line): each sweep is a box (every part moves
// along one of its own axes), tested against the mesh's triangles exactly, so that a rib or a pin narrower than a
// finger is not missed. Then each pad, closing from the pre-grasp opening, must meet nothing more than
// `contact_tolerance_m` before its contact along the closing rays: a pad that first meets the part a little way from
// the sampled contact still closes on it (the evaluation's trials hold such grasps), so the closing is not held to an
// exact sweep.
bool Sampler::collides(const Eigen::Isometry3d& tcp, double pre_grasp_width, double width) const {
    const ParallelJaw& g = gripper_;
    const Eigen::Vector3d x = tcp.linear().col(0);
    const double tip = 0.5 * g.pad_length_m;
    const double palm_face = tip - g.finger_length_m;
    // The volume a part sweeps: the box between two corners given in the TCP frame.
    const auto sweep_meets = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return bvh_.overlaps({tcp * (0.5 * (a + b)), tcp.linear(), 0.5 * (b - a).cwiseAbs()});
    };
    const double across = 0.5 * g.finger_width_m, inner = 0.5 * pre_grasp_width;
    for (const double side : {-1.0, 1.0}) {
        if (sweep_meets({side * inner, -across, tip - approach_length_},
                        {side * (inner + g.finger_thickness_m), across, tip})) {
            return true;
        }
    }
    if (sweep_meets({-0.5 * g.palm_width_m, -0.5 * g.palm_depth_m, palm_face - approach_length_},
                    {0.5 * g.palm_width_m, 0.5 * g.palm_depth_m, palm_face})) {
        return true;
    }
    const double closing = 0.5 * (pre_grasp_width - width) - settings_.contact_tolerance_m;
    for (const double side : {-1.0, 1.0}) {
        for (const double py : closing_rays_.across) {
            for (const double pz : closing_rays_.along) {
                if (path_hits(tcp * Eigen::Vector3d(side * inner, py, pz), -side * x, closing)) return true;
            }
        }
    }
    return false;
}

}  // namespace antipodal
