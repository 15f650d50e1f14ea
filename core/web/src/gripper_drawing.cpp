#include <grasp/config/gripper_description.hpp>
#include <grasp/sdk/registry.hpp>
#include <grasp/web/gripper_drawing.hpp>

namespace grasp::web {

using nlohmann::json;

json gripper_drawings(const std::filesystem::path& description, const dataset::Registry& registry) {
    std::optional<config::GripperModel> given;
    if (!description.empty()) given = config::read_gripper_description(description);
    json grippers = json::object();
    for (const int type : {sdk::registry::gripper::parallel_two_finger, sdk::registry::gripper::pneumatic_two_finger}) {
        sdk::ParallelJaw jaw;
        const auto* described = given ? std::get_if<sdk::ParallelJaw>(&*given) : nullptr;
        if (described && described->gripper_type == type) jaw = *described;
        jaw.gripper_type = type;
        grippers[std::to_string(type)] = sdk::to_json(jaw);
    }
    const auto* cup = given ? std::get_if<sdk::SuctionCup>(&*given) : nullptr;
    grippers[std::to_string(sdk::registry::gripper::suction_cup)] = sdk::to_json(cup ? *cup : sdk::SuctionCup{});
    json layouts = json::object(), joints = json::object();
    for (const auto& [id, type] : registry.grippers()) {
        json names = json::array();
        for (const dataset::GripperParameter& parameter : type.parameters) names.push_back(parameter.name);
        layouts[std::to_string(id)] = std::move(names);
        if (!type.dof_joints.empty()) joints[std::to_string(id)] = type.dof_joints;
    }
    return {{"gripper", given ? config::to_json(*given) : json()},
            {"grippers", std::move(grippers)},
            {"layouts", std::move(layouts)},
            {"dof_joints", std::move(joints)}};
}

}  // namespace grasp::web
