// The one JSON form of a pose: {"position": [x, y, z], "orientation": [x, y, z, w]}, as the selection answers, the
// teaching journal and the tracker protocol write it.
#pragma once

#include "grasp/geometry/pose.hpp"

#include <nlohmann/json.hpp>

namespace grasp::geometry {

nlohmann::json pose_to_json(const Pose& pose);

}  // namespace grasp::geometry
