// The physics behind grasp trials, independent of the engine: a scene of one rigid object, a parallel-jaw gripper or
// a suction cup, and an optional support plane; a simulation a trial drives by moving the hand, gripping and stepping.
// The trial protocol (docs/evaluation.md) is written against these classes only, so a second engine can be put beside
// MuJoCo to cross-check its verdicts.
#pragma once

#include <grasp/geometry/pose.hpp>
#include <grasp/sdk/parallel_jaw.hpp>

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace grasp::physics {

// One convex piece of an object, as points in the object's frame (metres); the engine collides their hull.
struct ConvexPart {
    std::vector<Eigen::Vector3d> vertices;
};

// A rigid object: a box, or convex parts (a convex decomposition of its mesh). The mass is spread by volume.
struct ObjectModel {
    std::optional<Eigen::Vector3d> box_half_extents;
    std::vector<ConvexPart> parts;
    double mass_kg = 0.1;
};

// A parallel-jaw gripper as its description has it (sdk::ParallelJaw: the TCP frame, the sizes, the force, the
// closing speed, and the boxes physics collides, sdk::boxes_of), with what physics alone needs.
struct ParallelJaw : sdk::ParallelJaw {
    double finger_mass_kg = 0.05;
};

// A suction cup in its TCP frame: the origin at the centre of the lip's face, z the approach (out of the cup, towards
// the object). The lip is an ellipse (its long axis along x) of segments; behind it the bellows and the mount. Under
// vacuum the cup pulls what its lip touches, or comes within `compliance_m` of (the bellows reach out), with at most
// vacuum × the lip's area: the load a real cup holds before it lets go.
struct SuctionCup {
    double lip_radius_m = 0.010;           // along x
    std::optional<double> lip_radius_y_m;  // along y, when the lip is an oval; else round
    double cup_height_m = 0.015;           // from the lip's face back to the mount
    double body_radius_m = 0.008;          // the mount behind the bellows
    double compliance_m = 0.003;
    double vacuum_pa = 60000.0;
    int lip_segments = 12;
    double radius_y_m() const { return lip_radius_y_m.value_or(lip_radius_m); }
    double holding_force_n() const { return vacuum_pa * std::acos(-1.0) * lip_radius_m * radius_y_m(); }
};

using Gripper = std::variant<ParallelJaw, SuctionCup>;

// The engine's settings that decide whether a pinch holds (docs/evaluation.md, "The physics recipe"). The defaults are
// the pinned recipe; core/physics/tests holds the tests that chose them.
struct Recipe {
    double timestep_s = 0.001;
    bool elliptic_cone = true;
    double impratio = 10.0;
    int noslip_iterations = 10;
    int condim = 4;  // 1 frictionless, 3 sliding, 4 also torsional, 6 also rolling
    bool multiccd = true;
    double torsional_friction_m = 0.005;     // MuJoCo's torsional coefficient: a length, the contact patch's radius
    double contact_time_constant_s = 0.002;  // contact stiffness (solref); at least two timesteps to stay stable
};

struct Scene {
    ObjectModel object;
    geometry::Pose object_in_world;
    Gripper gripper;
    geometry::Pose hand_in_world;            // the TCP
    std::optional<double> opening_m;         // a jaw's opening before it closes (a pre-grasp width), else fully open
    double friction = 0.8;                   // one coefficient for every surface (pads, object, support)
    std::optional<double> support_height_m;  // a horizontal plane under the object, or none: it floats
    Recipe recipe;
};

// What touches what, as of the last step.
struct Contacts {
    bool left_pad = false;           // a finger on the -x side touches the object
    bool right_pad = false;          // the +x side
    int lip_segments_on_object = 0;  // a cup's lip segments that touch the object, or are within its compliance
    bool palm_on_object = false;     // the palm, or a cup's bellows or mount
    bool gripper_on_support = false;
    bool object_on_support = false;
};

class Simulation {
public:
    virtual ~Simulation() = default;
    // The hand follows where it is put, as on a stiff robot arm, and pushes whatever is in the way.
    virtual void move_hand(const geometry::Pose& tcp_in_world) = 0;
    // Each finger pushes towards the other with this force (newtons); negative opens. A cup pulls what its lip holds
    // with this force, at most its holding force; zero or less releases.
    virtual void grip(double force_n) = 0;
    virtual void set_gravity(bool on) = 0;
    // A force on the object's centre of mass, in the world frame (a tug), held until changed.
    virtual void push_object(const Eigen::Vector3d& force_n) = 0;
    virtual void step(double seconds) = 0;

    virtual double time() const = 0;
    virtual geometry::Pose object_pose() const = 0;
    virtual geometry::Pose hand_pose() const = 0;  // the TCP, where the hand really is
    virtual double opening_m() const = 0;          // between the pads' inner faces; 0 for a cup
    virtual Contacts contacts() const = 0;
};

class Engine {
public:
    virtual ~Engine() = default;
    virtual std::string name() const = 0;  // with its version, for reports
    // Throws std::invalid_argument for a scene the engine cannot build (with the engine's own words).
    virtual std::unique_ptr<Simulation> create(const Scene& scene) const = 0;
    // The volume the engine collides and weighs (m³): the sum of the parts' hulls, or the box's.
    virtual double volume(const ObjectModel& object) const = 0;
};

std::unique_ptr<Engine> mujoco_engine();

}  // namespace grasp::physics
