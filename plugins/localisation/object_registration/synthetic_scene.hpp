// Synthetic depth-camera scenes with a known object pose, for the registration tests and the demo's shipped
// scene: the object's mesh on a table top beside a distractor box, seen by a pinhole camera through a z-buffer (so
// self-occluded and hidden surfaces are missing, as in a real capture), with depth noise.
#pragma once

#include "model_views.hpp"
#include "registration.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace object_registration {

struct SyntheticCamera {
    Eigen::Isometry3d camera_to_world = Eigen::Isometry3d::Identity();  // z forward, x right, y down
    Pinhole pinhole;
    double depth_noise_m = 0.001;
};

struct SyntheticScene {
    Model object;  // the mesh's surface samples, in the object's frame
    Eigen::Isometry3d object_to_world = Eigen::Isometry3d::Identity();
    double table_height_m = 0.0;                        // world z of the table top
    double table_half_size_m = 0.4;                     // around the object
    Eigen::Vector3d distractor_offset{0.15, 0.1, 0.0};  // of a 6 x 6 x 10 cm box standing on the table, from the object
    unsigned seed = 1;
};

// The world z of the object's lowest point: where a table under it must be.
double lowest_point(const SyntheticScene& scene);

// The visible points in the camera's frame, one per pixel at most.
std::vector<float> render(const SyntheticScene& scene, const SyntheticCamera& camera);

}  // namespace object_registration
