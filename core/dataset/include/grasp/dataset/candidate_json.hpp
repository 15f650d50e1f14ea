// A candidate's one JSON shape, beside the type (as MoveIt keeps robot_state/conversions.h beside RobotState): what
// the GUI draws, GET /datasets/NAME lists, and POST /select's ranking carries. hosts/web-gui reads this shape.
#pragma once

#include <grasp/dataset/candidate.hpp>

#include <nlohmann/json.hpp>

namespace grasp::dataset {

// id, method, gripper, parameters, dofs, parent_frame_id, position, orientation ([x, y, z, w]), and the keys outside
// the standard (a synthesis' quality, say) under `extras`, as JSON values.
nlohmann::json to_json(const Candidate& candidate);

}  // namespace grasp::dataset
