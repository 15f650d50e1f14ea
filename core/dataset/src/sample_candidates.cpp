#include <grasp/dataset/sample_candidates.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace grasp::dataset {

std::vector<Candidate> sample_candidates(std::size_t count, uint32_t seed, const CandidateSampling& sampling) {
    std::mt19937 random(seed);
    // One normal distribution for the whole run: it hands out its draws in pairs.
    std::normal_distribution<double> gaussian(0.0, 1.0);
    const auto uniform = [&](double low, double high) {
        return std::uniform_real_distribution<double>(low, high)(random);
    };
    const auto random_pose = [&] {
        geometry::Pose pose;
        for (int axis = 0; axis < 3; ++axis) pose.position[axis] = uniform(sampling.low[axis], sampling.high[axis]);
        if (!sampling.from_above_max_tilt_deg) {
            const double w = gaussian(random), x = gaussian(random), y = gaussian(random), z = gaussian(random);
            pose.orientation = Eigen::Quaterniond(w, x, y, z).normalized();
            return pose;
        }
        const double tilt = *sampling.from_above_max_tilt_deg;
        const double about_x = uniform(-tilt, tilt), about_y = uniform(-tilt, tilt), yaw = uniform(-180, 180);
        const Eigen::Quaterniond down(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
        pose.orientation =
            geometry::from_zyx({geometry::degrees_to_radians(about_x), geometry::degrees_to_radians(about_y),
                                geometry::degrees_to_radians(yaw)}) *
            down;
        return pose;
    };
    const std::size_t copies = sampling.copies_per_grasp == 0 ? 1 : sampling.copies_per_grasp;
    std::vector<Candidate> candidates(count, sampling.prototype);
    geometry::Pose shown;
    for (std::size_t i = 0; i < count; ++i) {
        Candidate& c = candidates[i];
        c.id = candidate_id(i);
        if (i % copies == 0) shown = random_pose();
        c.pose = shown;
        if (copies == 1) continue;
        const double dx = gaussian(random), dy = gaussian(random), dz = gaussian(random);
        c.pose.position += sampling.copy_position_sigma_m * Eigen::Vector3d(dx, dy, dz);
        const double a = gaussian(random), b = gaussian(random), g = gaussian(random);
        const double sigma = sampling.copy_angle_sigma_deg;
        c.pose.orientation = (shown.orientation * geometry::from_zyx({geometry::degrees_to_radians(sigma * a),
                                                                      geometry::degrees_to_radians(sigma * b),
                                                                      geometry::degrees_to_radians(sigma * g)}))
                                 .normalized();
    }
    return candidates;
}

}  // namespace grasp::dataset
