// The one JSON form of a pose: {"position": [x, y, z], "orientation": [x, y, z, w]}, as the selection answers, the
// teaching journal and the tracker protocol write it.
#pragma once

#include "grasp/geometry/pose.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace grasp::geometry {

nlohmann::json pose_to_json(const Pose& pose);

// The inverse, as configurations write it: a missing position is the origin, a missing orientation the identity;
// the quaternion is normalised. Throws std::invalid_argument naming `key` (e.g. "marker_to_tcp.orientation").
Pose pose_from_json(const nlohmann::json& value, const std::string& key);

}  // namespace grasp::geometry
