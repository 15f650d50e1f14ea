// A candidate's one JSON shape, beside the type (as MoveIt keeps robot_state/conversions.h beside RobotState): what
// the GUI draws, GET /datasets/NAME lists, and POST /select's ranking carries. hosts/web-gui reads this shape.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/plugin_api/views.h>

#include <nlohmann/json.hpp>

namespace grasp::dataset {

// id, method, gripper, parameters, dofs, parent_frame_id, position, orientation ([x, y, z, w]), quality (quality_of:
// a number or null), and the keys outside the standard under `extras` (extras_json's shape).
nlohmann::json to_json(const Candidate& candidate);

// The same shape for a candidate seen through the C ABI (a plugin's view of the dataset), whose extras are the host's
// extra_json (extras_json's shape) already; a view without an id is candidate_<index>.
nlohmann::json to_json(const grasp_candidate& view, std::size_t index);

// The keys outside the standard as one JSON object, a section's keys in an object of their own ({"quality": 0.8,
// "antipodal": {"width": 0.04}}): the candidate JSON's `extras`, and what a plugin sees as extra_json.
nlohmann::json extras_json(const std::vector<ExtraKey>& extras);

}  // namespace grasp::dataset
