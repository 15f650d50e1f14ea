#include "grasp/geometry/pose_json.hpp"

namespace grasp::geometry {

nlohmann::json pose_to_json(const Pose& pose) {
    const auto& p = pose.position;
    const auto& q = pose.orientation;
    return {{"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

}  // namespace grasp::geometry
