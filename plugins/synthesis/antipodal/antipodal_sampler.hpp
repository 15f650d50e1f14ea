// Antipodal grasps for a parallel-jaw gripper on a triangle mesh (docs/domain.md §3, thesis §2.1): a surface point, its
// partner where the inward normal leaves the object, the friction cones, ε, the width against the stroke, then approach
// directions about the grasp axis, each checked for the fingers' and palm's collision along a straight approach from
// outside the object and the pads' along the closing motion. A library of its own so that the benchmark and the tests
// run it without the plugin ABI.
#pragma once

#include <grasp/geometry/mesh_bvh.hpp>
#include <grasp/geometry/mesh_surface.hpp>
#include <grasp/quality/grasp_quality.hpp>
#include <grasp/sdk/parallel_jaw.hpp>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <optional>
#include <random>
#include <string>
#include <vector>

namespace antipodal {

// The gripper: the SDK's reading of a parallel-jaw description (grasp/sdk/parallel_jaw.hpp), shared with the
// evaluation's physics trials.
using grasp::sdk::parallel_jaw_from_json;
using grasp::sdk::ParallelJaw;

struct Settings {
    grasp::quality::ContactModel contact;  // μ, cone edges, soft-finger torsion
    int approach_samples = 8;              // approach directions about each grasp axis
    double clearance_m = 0.002;            // the pre-grasp opening exceeds the width by at least this on each side
    double contact_tolerance_m = 0.001;    // a pad may meet the object this much before the contact point
    int collision_grid = 3;                // closing rays a side of each pad (the approach's sweeps are exact)
    double torque_scale_m = 0.0;           // ε's characteristic length; 0: the object's radius about its centroid
    int robust_samples = 0;                // > 0: quality is the probability of force closure under noise
    grasp::quality::Noise noise;
    bool epsilon_from_hull = false;  // the reference: ε from a qhull hull per grasp
};

struct Grasp {
    Eigen::Vector3d position;  // the TCP, object frame
    Eigen::Quaterniond orientation;
    double width = 0.0;
    double pre_grasp_width = 0.0;
    double release_width = 0.0;
    double epsilon = 0.0;
    double quality = 0.0;  // ε, or the probability of force closure with robust_samples
};

// Why a sample gave no grasp: the benchmark's and the tests' accounting.
enum class Verdict { grasp, no_partner, too_wide, too_narrow, not_antipodal, no_closure, collides, below_quality };

struct Evaluation {
    int pairs = 0;       // contact pairs that reached the quality step
    int approaches = 0;  // approach directions checked for collision
    std::vector<Verdict> verdicts;
};

class Sampler {
public:
    // Throws std::invalid_argument on a mesh without area.
    Sampler(std::vector<float> vertices, std::vector<uint32_t> triangles, ParallelJaw gripper, Settings settings);

    // One surface sample: its grasps (up to approach_samples) at or above `min_quality`, appended to `grasps`.
    Verdict sample(std::mt19937_64& random, double min_quality, std::vector<Grasp>& grasps,
                   Evaluation& evaluation) const;

    // The grasps of the contact pair at surface point `point` (outward normal `normal`), for tests.
    Verdict grasps_at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double first_angle,
                      double min_quality, std::vector<Grasp>& grasps, Evaluation& evaluation) const;

    const Eigen::Vector3d& centre_of_mass() const { return frame_.centre_of_mass; }
    double torque_scale() const { return frame_.characteristic_length_m; }
    const ParallelJaw& gripper() const { return gripper_; }

private:
    bool collides(const Eigen::Isometry3d& tcp, double pre_grasp_width, double width) const;
    bool path_hits(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double length) const;

    grasp::geometry::MeshSurface surface_;
    grasp::geometry::MeshBvh bvh_;
    ParallelJaw gripper_;
    Settings settings_;
    grasp::quality::Frame frame_;
    double approach_length_ = 0.0;
    // The closing rays' offsets across each pad and along it, fixed by the gripper.
    struct ClosingRays {
        std::vector<double> across, along;
    } closing_rays_;
};

}  // namespace antipodal
