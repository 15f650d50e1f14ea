#include "mjcf.hpp"

#include <Eigen/SVD>

#include <cmath>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace grasp::physics::mjcf {

namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

std::string triple(const Eigen::Vector3d& v) { return number(v.x()) + " " + number(v.y()) + " " + number(v.z()); }

std::string pose_attributes(const geometry::Pose& pose) {
    const Eigen::Quaterniond& q = pose.orientation;
    return "pos=\"" + triple(pose.position) + "\" quat=\"" + number(q.w()) + " " + number(q.x()) + " " + number(q.y()) +
           " " + number(q.z()) + "\"";
}

void object_assets(std::ostringstream& xml, const ObjectModel& object) {
    if (object.box_half_extents) return;
    xml << "<asset>";
    for (std::size_t i = 0; i < object.parts.size(); ++i) {
        xml << "<mesh name=\"part" << i << "\" vertex=\"";
        for (const Eigen::Vector3d& v : object.parts[i].vertices) xml << triple(v) << ' ';
        xml << "\"/>";
    }
    xml << "</asset>\n";
}

// `mass` is the box's mass, or else each part's density.
void object_geoms(std::ostringstream& xml, const ObjectModel& object, const std::string& mass_or_density) {
    if (object.box_half_extents) {
        xml << "<geom name=\"object_box\" type=\"box\" size=\"" << triple(*object.box_half_extents) << "\" "
            << mass_or_density << "/>";
        return;
    }
    for (std::size_t i = 0; i < object.parts.size(); ++i) {
        xml << "<geom name=\"object_part" << i << "\" type=\"mesh\" mesh=\"part" << i << "\" " << mass_or_density
            << "/>";
    }
}

void check(const ObjectModel& object) {
    if (!object.box_half_extents && object.parts.empty()) throw std::invalid_argument("the object has no shape");
    if (object.box_half_extents && !(object.box_half_extents->minCoeff() > 0.0)) {
        throw std::invalid_argument("the object's box has a side that is not positive");
    }
    for (const ConvexPart& part : object.parts) {
        if (part.vertices.size() < 4) throw std::invalid_argument("a convex part has fewer than 4 vertices");
        // MuJoCo hands a flat part to qhull, which prints a page to stderr before failing: said here in a line.
        Eigen::MatrixXd points(3, static_cast<Eigen::Index>(part.vertices.size()));
        for (std::size_t i = 0; i < part.vertices.size(); ++i)
            points.col(static_cast<Eigen::Index>(i)) = part.vertices[i];
        points.colwise() -= points.rowwise().mean();
        const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::MatrixXd>(points).singularValues();
        if (!(spread.allFinite() && spread[2] > 1e-9 * spread[0])) {
            throw std::invalid_argument("a convex part is flat or not finite: its points span no volume");
        }
    }
    if (!(object.mass_kg > 0.0)) throw std::invalid_argument("the object's mass is not positive");
}

Eigen::Vector3d vector(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

// A box of the description's at its place in the hand, or in a finger's body (which is at the finger's place at full
// opening less its place at zero: the box's centre is its place in either).
void box_geom(std::ostringstream& xml, const sdk::GripperBox& box, double mass_kg) {
    xml << "<geom name=\"" << box.part << "\" type=\"box\" pos=\"" << triple(vector(box.centre)) << "\" size=\""
        << triple(vector(box.size) / 2.0) << "\" mass=\"" << number(mass_kg) << "\"/>";
}

// A finger: a body that slides along x from fully open, carrying the description's boxes on its side. The stops are
// as stiff as contacts: MuJoCo's default lets a 20 N opening force push 7 mm past one.
void finger(std::ostringstream& xml, const ParallelJaw& jaw, bool left, double damping, double limit_time_constant_s) {
    const int side = left ? -1 : 1;
    const std::string name = left ? left_finger_body : right_finger_body;
    xml << "<body name=\"" << name << "\" pos=\"" << number(side * jaw.stroke_max_m / 2.0) << " 0 0\">"
        << "<joint name=\"" << (left ? left_joint : right_joint) << "\" type=\"slide\" axis=\"" << number(-side)
        << " 0 0\" limited=\"true\" range=\"0 " << number(jaw.stroke_max_m / 2.0) << "\" damping=\"" << number(damping)
        << "\" solreflimit=\"" << number(limit_time_constant_s) << " 1\"/>";
    for (const sdk::GripperBox& box : sdk::boxes_of(jaw)) {
        if (box.opens != side) continue;
        const bool pad = box.part.rfind("pad", 0) == 0;
        box_geom(xml, box, pad ? jaw.finger_mass_kg : jaw.finger_mass_kg / 10.0);
    }
    xml << "</body>";
}

void check(const ParallelJaw& jaw) {
    bool positive = jaw.stroke_max_m > 0.0 && jaw.finger_length_m >= jaw.pad_length_m;
    for (const sdk::GripperBox& box : sdk::boxes_of(jaw)) positive = positive && vector(box.size).minCoeff() > 0.0;
    if (!positive) {
        throw std::invalid_argument("the gripper has a size that is not positive, or fingers shorter than their pads");
    }
    if (!(jaw.force_n > 0.0 && jaw.velocity_mps > 0.0 && jaw.finger_mass_kg > 0.0)) {
        throw std::invalid_argument("the gripper's force, closing speed and finger mass must be positive");
    }
}

void check(const SuctionCup& cup) {
    if (!(cup.lip_radius_m > 0.0 && cup.radius_y_m() > 0.0 && cup.cup_height_m > 0.0 && cup.body_radius_m > 0.0 &&
          cup.compliance_m >= 0.0)) {
        throw std::invalid_argument("the suction cup has a size that is not positive");
    }
    if (!(cup.vacuum_pa > 0.0 && std::isfinite(cup.vacuum_pa))) {
        throw std::invalid_argument("the suction cup's vacuum must be positive");
    }
    if (cup.lip_segments < 3) throw std::invalid_argument("a cup's lip needs at least 3 segments");
}

// The palm and the two fingers, inside the hand's body; returns the actuators.
std::string jaw_hand(std::ostringstream& xml, const ParallelJaw& jaw, const Recipe& recipe) {
    for (const sdk::GripperBox& box : sdk::boxes_of(jaw)) {
        if (box.opens == 0) box_geom(xml, box, hand_mass_kg);
    }
    const double damping = jaw.force_n / jaw.velocity_mps;
    finger(xml, jaw, true, damping, recipe.contact_time_constant_s);
    finger(xml, jaw, false, damping, recipe.contact_time_constant_s);
    std::ostringstream actuators;
    for (const char* joint : {left_joint, right_joint}) {
        actuators << "<motor joint=\"" << joint << "\" ctrllimited=\"true\" ctrlrange=\"" << number(-jaw.force_n) << " "
                  << number(jaw.force_n) << "\"/>";
    }
    return actuators.str();
}

// The mount and the bellows in the hand's body, the lip's segments in a body of their own (the adhesion acts on a
// body's geoms). The bellows and the mount are square boxes inside their circles: as cylinders, MuJoCo 2.2.2's general
// convex collider found contacts between the bellows and a box 1 mm away and shot a held box off at metres a second.
// The lip is a ring of small spheres, not a disc: a disc meets a face in one point, which lets a held part pivot about
// it, where a real lip's ring resists the moment; thin boxes as segments were thrown off a face as the cylinders were.
// The spheres reach out by the compliance through their margin; the gap keeps them from pushing until they touch.
std::string cup_hand(std::ostringstream& xml, const SuctionCup& cup) {
    constexpr double lip_thickness = 0.001, mount_length = 0.03;
    const double bellows_half_x = 0.8 * cup.lip_radius_m / std::sqrt(2.0);
    const double bellows_half_y = 0.8 * cup.radius_y_m() / std::sqrt(2.0);
    const double mount_half_side = cup.body_radius_m / std::sqrt(2.0);
    const double bellows_length = cup.cup_height_m - lip_thickness;
    xml << "<geom name=\"mount\" type=\"box\" pos=\"0 0 " << number(-cup.cup_height_m - mount_length / 2.0)
        << "\" size=\"" << number(mount_half_side) << " " << number(mount_half_side) << " "
        << number(mount_length / 2.0) << "\" mass=\"" << number(hand_mass_kg)
        << "\"/><geom name=\"bellows\" type=\"box\" pos=\"0 0 " << number(-lip_thickness - bellows_length / 2.0)
        << "\" size=\"" << number(bellows_half_x) << " " << number(bellows_half_y) << " "
        << number(bellows_length / 2.0) << "\" mass=\"0.01\"/><body name=\"" << lip_body << "\">";
    const double pi = std::acos(-1.0);
    for (int i = 0; i < cup.lip_segments; ++i) {
        const double angle = 2.0 * pi * i / cup.lip_segments;
        const Eigen::Vector3d centre(std::cos(angle) * cup.lip_radius_m, std::sin(angle) * cup.radius_y_m(),
                                     -lip_thickness / 2.0);
        xml << "<geom name=\"lip" << i << "\" type=\"sphere\" pos=\"" << triple(centre) << "\" size=\""
            << number(lip_thickness / 2.0) << "\" margin=\"" << number(cup.compliance_m) << "\" gap=\""
            << number(cup.compliance_m) << "\" mass=\"0.001\"/>";
    }
    xml << "</body>";
    return "<adhesion body=\"" + std::string(lip_body) + "\" ctrlrange=\"0 " + number(cup.holding_force_n()) +
           "\" gain=\"1\"/>";
}

}  // namespace

void check(const Scene& scene) {
    check(scene.object);
    std::visit([](const auto& gripper) { check(gripper); }, scene.gripper);
    const Recipe& recipe = scene.recipe;
    if (!(recipe.timestep_s > 0.0 && recipe.contact_time_constant_s >= 2.0 * recipe.timestep_s)) {
        throw std::invalid_argument("the recipe's contact time constant must be at least two timesteps");
    }
    if (!(scene.friction > 0.0)) throw std::invalid_argument("the friction coefficient is not positive");
}

std::string scene(const Scene& scene, double object_density) {
    check(scene);
    const Recipe& recipe = scene.recipe;
    std::ostringstream xml;
    xml << "<mujoco model=\"grasp_trial\">\n<compiler angle=\"radian\"/>\n"
        << "<option timestep=\"" << number(recipe.timestep_s) << "\" cone=\""
        << (recipe.elliptic_cone ? "elliptic" : "pyramidal") << "\" impratio=\"" << number(recipe.impratio)
        << "\" noslip_iterations=\"" << recipe.noslip_iterations << "\" gravity=\"0 0 -9.81\">"
        << "<flag multiccd=\"" << (recipe.multiccd ? "enable" : "disable") << "\"/></option>\n"
        << "<default><geom condim=\"" << recipe.condim << "\" friction=\"" << number(scene.friction) << " "
        << number(recipe.torsional_friction_m) << " 0.0001\" solref=\"" << number(recipe.contact_time_constant_s)
        << " 1\"/></default>\n";
    object_assets(xml, scene.object);
    xml << "<worldbody>\n";
    if (scene.support_height_m) {
        // In a body of its own: MuJoCo places the world body's geoms once, a fixed body's at every step, so a trial
        // can move it on a copy of the compiled model.
        xml << "<body name=\"" << support_body << "\" pos=\"0 0 " << number(*scene.support_height_m)
            << "\"><geom name=\"support\" type=\"plane\" size=\"2 2 0.01\"/></body>\n";
    }
    // The hand is a free body welded to a mocap target: a mocap body has no velocity, so pads moved with it would
    // slide over what they hold instead of carrying it by friction.
    xml << "<body name=\"" << hand_target_body << "\" mocap=\"true\" " << pose_attributes(scene.hand_in_world)
        << "/>\n<body name=\"" << hand_body << "\" " << pose_attributes(scene.hand_in_world) << "><freejoint/>";
    const auto* jaw = std::get_if<ParallelJaw>(&scene.gripper);
    const std::string actuators =
        jaw ? jaw_hand(xml, *jaw, recipe) : cup_hand(xml, std::get<SuctionCup>(scene.gripper));
    xml << "</body>\n<body name=\"" << object_body << "\" " << pose_attributes(scene.object_in_world)
        << "><freejoint/>";
    object_geoms(xml, scene.object,
                 scene.object.box_half_extents ? "mass=\"" + number(scene.object.mass_kg) + "\""
                                               : "density=\"" + number(object_density) + "\"");
    xml << "</body>\n</worldbody>\n";
    if (jaw) {  // the fingers slide along the palm's face
        xml << "<contact><exclude body1=\"" << hand_body << "\" body2=\"" << left_finger_body << "\"/><exclude body1=\""
            << hand_body << "\" body2=\"" << right_finger_body << "\"/></contact>\n";
    }
    xml << "<equality><weld body1=\"" << hand_target_body << "\" body2=\"" << hand_body << "\" solref=\""
        << number(recipe.contact_time_constant_s) << " 1\" solimp=\"0.99 0.999 0.001\"/>";
    if (jaw) {
        // The fingers are coupled, as a parallel gripper's linkage couples them: free fingers let a held part and
        // both fingers slide together along the jaw axis whenever gravity has a component along it.
        xml << "<joint joint1=\"" << left_joint << "\" joint2=\"" << right_joint << "\" solref=\""
            << number(recipe.contact_time_constant_s) << " 1\"/>";
    }
    xml << "</equality>\n<actuator>" << actuators << "</actuator>\n</mujoco>\n";
    return xml.str();
}

std::string object_alone(const ObjectModel& object) {
    check(object);
    std::ostringstream xml;
    xml << "<mujoco>";
    object_assets(xml, object);
    xml << "<worldbody><body name=\"" << object_body << "\"><freejoint/>";
    object_geoms(xml, object, "density=\"1\"");
    xml << "</body></worldbody></mujoco>";
    return xml.str();
}

}  // namespace grasp::physics::mjcf
