// The one reader and writer of poses in JSON and text. Written as {"position": [x, y, z], "orientation":
// [x, y, z, w]} (selection answers, the teaching journal, the tracker protocol); read in every form users write:
//   [x, y, z, qx, qy, qz, qw]                                    (graspd's requests)
//   {"position": [x, y, z], "orientation": [x, y, z, w]}          (configurations, the journal)
//   {"position": {x, y, z}, "orientation": {x, y, z, w}}          (the dataset standard's form)
// and as text "x y z qx qy qz qw" (commas allowed) on command lines. Metres, a quaternion normalised on reading.
#pragma once

#include "grasp/geometry/pose.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace grasp::geometry {

// A pose that cannot be read: key() names where it is ("marker_to_tcp.orientation"), problem() what is wrong.
class PoseError : public std::invalid_argument {
public:
    PoseError(const std::string& key, const std::string& problem);
    const std::string& key() const { return key_; }
    const std::string& problem() const { return problem_; }

private:
    std::string key_, problem_;
};

nlohmann::json pose_to_json(const Pose& pose);

// In an object, a missing position is the origin and a missing orientation the identity. Non-numbers, non-finite
// values and a zero quaternion are a PoseError naming `key` or the member within it.
Pose pose_from_json(const nlohmann::json& value, const std::string& key);

// "x y z qx qy qz qw"; a PoseError naming `key` (e.g. the command-line option) otherwise.
Pose pose_from_text(const std::string& text, const std::string& key);

}  // namespace grasp::geometry
