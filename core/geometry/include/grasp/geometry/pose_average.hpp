// The mean of a window of pose samples (a tracker's acquisition window, docs/domain.md §4) and how far the samples
// stray from it, so a caller can refuse a window during which the target moved.
#pragma once

#include "grasp/geometry/pose.hpp"

#include <vector>

namespace grasp::geometry {

struct PoseAverage {
    Pose mean;
    double max_translation = 0.0;  // metres: the farthest sample position from the mean
    double max_rotation = 0.0;     // radians: the largest sample rotation away from the mean
    std::size_t samples = 0;
};

// Positions are averaged arithmetically; orientations by Markley's method (the principal eigenvector of Σ q qᵀ),
// which is the rotation closest to all samples and, unlike averaging components, ignores the sign ambiguity of
// quaternions (q and −q are the same rotation). Throws std::invalid_argument on an empty window.
PoseAverage average_poses(const std::vector<Pose>& samples);

}  // namespace grasp::geometry
