// A gripper description file (configs/grippers/*.yaml) as the hosts read it: parsed once, by the SDK's readers that
// the synthesis plugins use too, every default applied there; its errors name the file, the line and the key.
// Evaluation builds its physics from the result, and the web GUI draws it as to_json gives it.
#pragma once

#include <grasp/sdk/parallel_jaw.hpp>
#include <grasp/sdk/suction_cup.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <variant>

namespace grasp::config {

using GripperModel = std::variant<sdk::ParallelJaw, sdk::SuctionCup>;

// A suction cup when the file says `gripper_type: 3`, else a parallel jaw. Throws InputError.
GripperModel read_gripper_description(const std::filesystem::path& file);

// The description with its defaults applied (and a jaw's boxes), as the GUI draws it.
nlohmann::json to_json(const GripperModel& gripper);

}  // namespace grasp::config
