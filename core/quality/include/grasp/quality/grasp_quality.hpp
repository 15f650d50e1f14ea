// Grasp quality for synthesis (docs/domain.md §3, thesis §2.1, §A.0.2): point contacts with Coulomb friction, their
// primitive wrenches about the object's centre of mass, force closure, the Ferrari–Canny ε (L1: the grasp wrench
// space is the convex hull of the union of the contacts' primitive wrenches) and the hull's volume through qhull,
// the antipodal test, and a robust quality (the probability of force closure under pose and friction noise).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace grasp::quality {

using Wrench = Eigen::Matrix<double, 6, 1>;  // force, then torque divided by the characteristic length

struct Contact {
    Eigen::Vector3d position;
    Eigen::Vector3d normal;  // the object's surface normal, pointing out of the object
};

struct ContactModel {
    double friction = 0.5;  // Coulomb μ
    int cone_edges = 8;     // the friction cone as a pyramid of this many edges
    // Soft fingers also resist torsion about the normal, up to `torsion` · μ · f_n (a length, metres). Two hard
    // contacts cannot resist torque about the line between them, so their wrenches span only 5 dimensions.
    bool soft_finger = true;
    double torsion_m = 0.005;
};

struct Frame {
    Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
    double characteristic_length_m = 0.05;  // torque is divided by it, so forces and torques compare
};

// Each contact's primitive wrenches for a unit normal force: one per cone edge, and with soft fingers each of
// those with plus and minus the torsion.
std::vector<Wrench> primitive_wrenches(const std::vector<Contact>& contacts, const ContactModel& model,
                                       const Frame& frame);

struct Quality {
    bool force_closure = false;
    double epsilon = 0.0;  // the radius of the largest ball about the origin inside the hull; 0 without closure
    double volume = 0.0;   // of the hull, 0 when it is flat
    std::string why;       // without closure: what kept it
};

// Builds the 6-D hull of `wrenches` with qhull.
Quality evaluate(const std::vector<Wrench>& wrenches);

// ε of two soft-finger contacts (0 without force closure) without building a hull, equal to
// evaluate(primitive_wrenches({a, b}, model, frame)).epsilon. Each contact's primitive wrenches form a 3-D prism (the
// cone's polygon times the two torsion signs), and every facet of the hull of two prisms joins a face of one to a
// face of the other: trying each such pair of faces, and keeping the planes that support both prisms, finds every
// facet. Hard contacts give 0 (two of them never close).
double two_contact_epsilon(const Contact& a, const Contact& b, const ContactModel& model, const Frame& frame);

// The line between the contacts lies inside both friction cones.
bool antipodal(const Contact& a, const Contact& b, double friction);

struct Noise {
    double position_m = 0.002;  // standard deviation of each contact's position, per axis
    double normal_rad = 0.05;   // of the normal's direction
    double friction = 0.1;      // of μ, relative (0.1: ±10 %)
    int samples = 100;
    uint64_t seed = 1;
};

// The share of `noise.samples` perturbed grasps that are in force closure. Seeded: the same inputs give the same
// answer.
double probability_of_force_closure(const std::vector<Contact>& contacts, const ContactModel& model, const Frame& frame,
                                    const Noise& noise);

}  // namespace grasp::quality
