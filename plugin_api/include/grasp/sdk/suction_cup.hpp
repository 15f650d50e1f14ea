// A suction cup's description (configs/grippers/*.yaml, gripper type 3), read once for every user: the suction
// synthesis plugin and the evaluation's physics trials. Header-only, like the rest of the SDK.
#pragma once

#include <grasp/sdk/registry.hpp>
#include <grasp/sdk/synthesis.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace grasp::sdk {

// The cup in its TCP frame: z the approach (into the surface), the TCP at the lip's centre, the lip an ellipse with
// its long axis along x.
struct SuctionCup {
    std::string name = "suction cup";
    double lip_length_m = 0.02;   // along x
    double lip_width_m = 0.02;    // along y
    double compliance_m = 0.003;  // how far the lip can stretch or compress to follow the surface
    double cup_height_m = 0.01;   // from the lip back to the body
    double body_radius_m = 0.015;
    double vacuum_kpa = 60.0;  // below ambient
    double approach_distance_m = 0.05;
    double friction = 0.5;  // lip on the part
};

// From a gripper description (configs/grippers/*.yaml as JSON); every key has a default. Throws
// std::invalid_argument naming the key.
inline SuctionCup suction_cup_from_json(const nlohmann::json& json) {
    const GripperDescription d(json, "a suction cup",
                               {"name", "description", "gripper_type", "lip", "compliance_m", "cup_height_m",
                                "body_radius_m", "vacuum_kpa", "approach_distance_m", "friction", "tcp_in_base"});
    SuctionCup cup;
    cup.name = d.text("name", cup.name);
    d.registry_number("gripper_type", registry::gripper::suction_cup,
                      {{registry::gripper::suction_cup, "suction_cup"}});
    if (d.contains("lip")) {
        if (!json.at("lip").is_object()) d.refuse("lip", "expected {length_m, width_m} or {diameter_m}");
        const GripperDescription lip = d.section("lip", {"diameter_m", "length_m", "width_m"});
        if (lip.contains("diameter_m")) {
            cup.lip_length_m = cup.lip_width_m = lip.positive("diameter_m", cup.lip_length_m);
        } else {
            cup.lip_length_m = lip.positive("length_m", cup.lip_length_m);
            cup.lip_width_m = lip.positive("width_m", cup.lip_width_m);
        }
        if (cup.lip_width_m > cup.lip_length_m) lip.refuse("width_m", "wider than lip/length_m");
    }
    cup.compliance_m = d.positive("compliance_m", cup.compliance_m);
    cup.cup_height_m = d.positive("cup_height_m", cup.cup_height_m);
    cup.body_radius_m = d.positive("body_radius_m", cup.body_radius_m);
    cup.vacuum_kpa = d.positive("vacuum_kpa", cup.vacuum_kpa);
    if (cup.vacuum_kpa > 101.325) d.refuse("vacuum_kpa", "more than the atmosphere (101.3 kPa)");
    cup.approach_distance_m = d.positive("approach_distance_m", cup.approach_distance_m);
    cup.friction = d.positive("friction", cup.friction);
    return cup;
}

// The description as read, every default applied: what a viewer draws, so that it never applies defaults of its own.
inline nlohmann::json to_json(const SuctionCup& cup) {
    return {{"kind", "suction_cup"},
            {"name", cup.name},
            {"gripper_type", registry::gripper::suction_cup},
            {"lip", {{"length_m", cup.lip_length_m}, {"width_m", cup.lip_width_m}}},
            {"compliance_m", cup.compliance_m},
            {"cup_height_m", cup.cup_height_m},
            {"body_radius_m", cup.body_radius_m},
            {"vacuum_kpa", cup.vacuum_kpa},
            {"approach_distance_m", cup.approach_distance_m}};
}

}  // namespace grasp::sdk
