#include "grasp/geometry/pose_json.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grasp::geometry {

nlohmann::json pose_to_json(const Pose& pose) {
    const auto& p = pose.position;
    const auto& q = pose.orientation;
    return {{"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

Pose pose_from_json(const nlohmann::json& value, const std::string& key) {
    if (!value.is_object()) throw std::invalid_argument(key + ": expected {position: [x, y, z], orientation: [x, y, z, w]}");
    auto numbers = [&](const char* member, std::vector<double> fallback, std::size_t count, const char* form) {
        const auto it = value.find(member);
        if (it == value.end()) return fallback;
        const bool numeric = it->is_array() && it->size() == count &&
                             std::all_of(it->begin(), it->end(), [](const nlohmann::json& v) { return v.is_number(); });
        if (!numeric) throw std::invalid_argument(key + "." + member + ": expected " + form);
        std::vector<double> out = it->get<std::vector<double>>();
        if (!std::all_of(out.begin(), out.end(), [](double v) { return std::isfinite(v); })) {
            throw std::invalid_argument(key + "." + member + ": must be finite");
        }
        return out;
    };
    const auto p = numbers("position", {0, 0, 0}, 3, "[x, y, z]");
    const auto q = numbers("orientation", {0, 0, 0, 1}, 4, "[x, y, z, w]");
    const Eigen::Quaterniond orientation(q[3], q[0], q[1], q[2]);
    if (!(orientation.norm() > 0.0)) throw std::invalid_argument(key + ".orientation: must be a non-zero quaternion");
    return {{p[0], p[1], p[2]}, orientation.normalized()};
}

}  // namespace grasp::geometry
