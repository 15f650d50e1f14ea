// A parallel-jaw gripper's description (configs/grippers/*.yaml, gripper types 1 and 2), read once for every user:
// the antipodal synthesis plugin and the evaluation's physics trials. Header-only, like the rest of the SDK.
#pragma once

#include <grasp/sdk/registry.hpp>
#include <grasp/sdk/synthesis.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace grasp::sdk {

// The gripper in its TCP frame, the one statement of its axes for synthesis, physics and the viewer: x the closing
// axis, z the approach (towards the object), y = z × x. The TCP is the centre of the pads, midway between the
// fingers; each finger reaches `finger_length_m` back from the pad's front edge to the palm's face, and the palm is a
// box behind that face. The defaults are a Robotiq 2F-85's (configs/grippers/robotiq_2f_85.yaml), written only here.
struct ParallelJaw {
    std::string name = "parallel jaw";
    int gripper_type = 1;  // the registry's parallel_two_finger (1) or pneumatic_two_finger (2)
    double stroke_min_m = 0.0;
    double stroke_max_m = 0.085;
    double finger_length_m = 0.06;
    double finger_width_m = 0.022;      // along y
    double finger_thickness_m = 0.010;  // along x
    double pad_length_m = 0.0375;       // along z, centred on the TCP
    double palm_width_m = 0.085;        // along x
    double palm_depth_m = 0.075;        // along y
    double palm_height_m = 0.02;        // along z, behind the palm's face
    double force_n = 125.0;
    double velocity_mps = 0.1;
    double grasping_model = 3.0;
    // Thesis Snippet 4.2: the pre-grasp and release openings are these multiples of the object's width (within the
    // stroke); narrower grasps than min_width_threshold are refused (flexible fingers cannot hold them).
    double approach_width_multiplier = 1.2;
    double release_width_multiplier = 1.2;
    double min_width_threshold_m = 0.0;
    std::optional<std::pair<double, double>> finger_joint;  // (open, closed): DOF from the width, linearly

    // The finger joint's value at an opening and back, linear between open (the stroke's maximum) and closed (its
    // minimum); nullopt without a finger_joint.
    std::optional<double> dof_for_width(double width_m) const {
        if (!finger_joint) return std::nullopt;
        const double closed_share = 1.0 - (width_m - stroke_min_m) / (stroke_max_m - stroke_min_m);
        return finger_joint->first + closed_share * (finger_joint->second - finger_joint->first);
    }
    std::optional<double> width_for_dof(double dof) const {
        if (!finger_joint || finger_joint->second == finger_joint->first) return std::nullopt;
        const double closed_share = (dof - finger_joint->first) / (finger_joint->second - finger_joint->first);
        return stroke_min_m + (1.0 - closed_share) * (stroke_max_m - stroke_min_m);
    }
};

// From a gripper description (configs/grippers/*.yaml as JSON); every key has a default. Throws
// std::invalid_argument naming the key. `tcp_in_base` (where the TCP lies in the gripper's base frame) is the
// host's, for `grasp convert` and the viewer; the plugins need no base frame.
inline ParallelJaw parallel_jaw_from_json(const nlohmann::json& json) {
    const GripperDescription d(json, "a parallel-jaw gripper",
                               {"name", "description", "gripper_type", "stroke_m", "finger", "pad", "palm", "force_n",
                                "velocity_mps", "grasping_model", "approach_width_multiplier",
                                "release_width_multiplier", "min_width_threshold", "finger_joint", "tcp_in_base"});
    ParallelJaw g;
    g.name = d.text("name", g.name);
    g.gripper_type = d.registry_number("gripper_type", g.gripper_type,
                                       {{registry::gripper::parallel_two_finger, "parallel_two_finger"},
                                        {registry::gripper::pneumatic_two_finger, "pneumatic_two_finger"}});
    if (d.contains("stroke_m")) {
        const auto& stroke = json.at("stroke_m");
        if (!stroke.is_array() || stroke.size() != 2 || !stroke[0].is_number() || !stroke[1].is_number() ||
            !(stroke[0].get<double>() >= 0.0) || !(stroke[1].get<double>() > stroke[0].get<double>())) {
            d.refuse("stroke_m", "expected [min, max] openings with 0 <= min < max");
        }
        g.stroke_min_m = stroke[0].get<double>();
        g.stroke_max_m = stroke[1].get<double>();
    }
    const GripperDescription finger = d.section("finger", {"length_m", "width_m", "thickness_m"});
    g.finger_length_m = finger.positive("length_m", g.finger_length_m);
    g.finger_width_m = finger.positive("width_m", g.finger_width_m);
    g.finger_thickness_m = finger.positive("thickness_m", g.finger_thickness_m);
    const GripperDescription pad = d.section("pad", {"length_m"});
    g.pad_length_m = pad.positive("length_m", g.pad_length_m);
    const GripperDescription palm = d.section("palm", {"width_m", "depth_m", "height_m"});
    g.palm_width_m = palm.positive("width_m", g.palm_width_m);
    g.palm_depth_m = palm.positive("depth_m", g.palm_depth_m);
    g.palm_height_m = palm.positive("height_m", g.palm_height_m);
    if (g.pad_length_m > g.finger_length_m) pad.refuse("length_m", "longer than finger/length_m");
    g.force_n = d.positive("force_n", g.force_n);
    g.velocity_mps = d.positive("velocity_mps", g.velocity_mps);
    g.grasping_model = d.non_negative("grasping_model", g.grasping_model);
    g.approach_width_multiplier = d.positive("approach_width_multiplier", g.approach_width_multiplier);
    g.release_width_multiplier = d.positive("release_width_multiplier", g.release_width_multiplier);
    if (g.approach_width_multiplier < 1.0 || g.release_width_multiplier < 1.0) {
        d.refuse("approach_width_multiplier", "the multipliers open the gripper, they must be >= 1");
    }
    g.min_width_threshold_m = d.non_negative("min_width_threshold", g.min_width_threshold_m);
    if (d.contains("finger_joint")) {
        const GripperDescription joint = d.section("finger_joint", {"open", "closed"});
        const nlohmann::json& j = joint.json();
        if (!j.contains("open") || !j.contains("closed") || !j.at("open").is_number() || !j.at("closed").is_number()) {
            d.refuse("finger_joint", "expected {open: radians, closed: radians}");
        }
        g.finger_joint = std::make_pair(j.at("open").get<double>(), j.at("closed").get<double>());
    }
    return g;
}

// One box of the gripper as physics collides it and the viewer draws it: in the TCP frame at zero opening; a
// finger's boxes move `opens` × opening / 2 along x (`opens` is -1 or +1), the palm's (0) stay.
struct GripperBox {
    std::string part;  // "pad-", "link-", "pad+", "link+", "palm"
    std::array<double, 3> centre{};
    std::array<double, 3> size{};  // full extents along x, y, z
    int opens = 0;
};

// Each finger is its pad and, from the pad's back edge to the palm's face, a link half the pad's thickness on its
// outer side: the pad stands proud of it, as on real fingers, so an object is held by the pads alone.
inline std::vector<GripperBox> boxes_of(const ParallelJaw& g) {
    const double t = g.finger_thickness_m, link = g.finger_length_m - g.pad_length_m;
    std::vector<GripperBox> boxes;
    for (const int side : {-1, 1}) {
        const std::string sign = side < 0 ? "-" : "+";
        boxes.push_back({"pad" + sign, {side * t / 2.0, 0.0, 0.0}, {t, g.finger_width_m, g.pad_length_m}, side});
        if (link > 0.0) {
            boxes.push_back({"link" + sign,
                             {side * 0.75 * t, 0.0, -(g.pad_length_m + link) / 2.0},
                             {t / 2.0, g.finger_width_m, link},
                             side});
        }
    }
    boxes.push_back({"palm",
                     {0.0, 0.0, g.pad_length_m / 2.0 - g.finger_length_m - g.palm_height_m / 2.0},
                     {g.palm_width_m, g.palm_depth_m, g.palm_height_m},
                     0});
    return boxes;
}

// The description as read, every default applied, and the boxes it makes: what a viewer draws, so that it never
// applies defaults of its own.
inline nlohmann::json to_json(const ParallelJaw& g) {
    nlohmann::json boxes = nlohmann::json::array();
    for (const GripperBox& b : boxes_of(g)) {
        boxes.push_back({{"part", b.part}, {"centre", b.centre}, {"size", b.size}, {"opens", b.opens}});
    }
    return {{"kind", "parallel_jaw"},
            {"name", g.name},
            {"gripper_type", g.gripper_type},
            {"stroke_m", {g.stroke_min_m, g.stroke_max_m}},
            {"finger",
             {{"length_m", g.finger_length_m}, {"width_m", g.finger_width_m}, {"thickness_m", g.finger_thickness_m}}},
            {"pad", {{"length_m", g.pad_length_m}}},
            {"palm", {{"width_m", g.palm_width_m}, {"depth_m", g.palm_depth_m}, {"height_m", g.palm_height_m}}},
            {"force_n", g.force_n},
            {"velocity_mps", g.velocity_mps},
            {"boxes", std::move(boxes)}};
}

}  // namespace grasp::sdk
