// Candidates drawn at random: the conformance suite's inputs and the benchmarks' data. One generator, so that
// "random grasps" is one distribution wherever it is used, and a seed gives the same candidates on every machine.
#pragma once

#include <grasp/dataset/candidate.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace grasp::dataset {

struct CandidateSampling {
    // Copied into every candidate but for its id (candidate_<index>) and its pose.
    Candidate prototype;
    // Positions are uniform in this box, in metres.
    Eigen::Vector3d low{-0.1, -0.1, -0.1}, high{0.1, 0.1, 0.1};
    // Unset: orientations uniform over all rotations (normalised Gaussian quaternions). Set: grasps from above, the
    // tool's z pointing down, tilted about x and y by up to this many degrees each and yawed anywhere.
    std::optional<double> from_above_max_tilt_deg;
    // Above 1: the candidates come in groups of this many noisy copies of one random grasp, as a taught dataset does
    // (an operator shows the same grasp again and again); each copy is moved and turned by Gaussian noise.
    std::size_t copies_per_grasp = 1;
    double copy_position_sigma_m = 0.0015;
    double copy_angle_sigma_deg = 2.0;
};

std::vector<Candidate> sample_candidates(std::size_t count, uint32_t seed, const CandidateSampling& sampling);

}  // namespace grasp::dataset
