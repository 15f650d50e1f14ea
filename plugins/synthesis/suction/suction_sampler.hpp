// Suction grasps on a triangle mesh (docs/domain.md §3, thesis Snippet 4.4): a surface point approached along its
// inward normal; the seal (the cup's lip, an ellipse, laid on the surface: every lip point must find surface within the
// lip's compliance of the others); the cup body's clearance along a straight approach from outside the object; and
// whether the vacuum holds the object's weight against pull-off, sliding, bending and twisting. A library of its own so
// that the tests run it without the plugin ABI.
#pragma once

#include <grasp/geometry/mesh_bvh.hpp>
#include <grasp/geometry/mesh_surface.hpp>
#include <grasp/sdk/suction_cup.hpp>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <optional>
#include <random>
#include <string>
#include <vector>

namespace suction {

using Cup = grasp::sdk::SuctionCup;

struct Settings {
    int lip_points = 24;  // rays round the lip
    int turns = 1;        // lip orientations about the approach (an oval lip's long axis)
    double object_mass_kg = 0.2;
    std::optional<Eigen::Vector3d> gravity;  // in the object frame; none: the worst of every direction
    double safety_factor = 2.0;              // the load may use 1/safety_factor of each capacity
};

struct Grasp {
    Eigen::Vector3d position;
    Eigen::Quaterniond orientation;
    double seal = 0.0;         // 1 - the lip's deviation from a plane over the compliance
    double load_margin = 0.0;  // 1 - the largest share of a capacity the load uses
    double quality = 0.0;      // seal · load_margin
};

enum class Verdict { grasp, no_seal, collides, too_heavy, below_quality };

class Sampler {
public:
    Sampler(std::vector<float> vertices, std::vector<uint32_t> triangles, Cup cup, Settings settings);

    // The grasps at one surface sample (up to `turns`) at or above `min_quality`, appended to `grasps`.
    Verdict sample(std::mt19937_64& random, double min_quality, std::vector<Grasp>& grasps) const;
    Verdict grasps_at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double first_angle,
                      double min_quality, std::vector<Grasp>& grasps) const;

    // The vacuum's pull (N): pressure times the lip's area.
    double holding_force() const;
    const Cup& cup() const { return cup_; }

private:
    std::optional<double> seal(const Eigen::Isometry3d& tcp) const;
    bool body_collides(const Eigen::Isometry3d& tcp) const;
    double load_share(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) const;

    grasp::geometry::MeshSurface surface_;
    grasp::geometry::MeshBvh bvh_;
    Cup cup_;
    Settings settings_;
    double from_outside_ = 0.0;
    std::vector<Eigen::Vector3d> gravity_directions_;
};

}  // namespace suction
