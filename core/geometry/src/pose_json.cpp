#include "grasp/geometry/pose_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace grasp::geometry {

PoseError::PoseError(const std::string& key, const std::string& problem) :
    std::invalid_argument(key.empty() ? problem : key + ": " + problem), key_(key), problem_(problem) {}

nlohmann::json pose_to_json(const Pose& pose) {
    const auto& p = pose.position;
    const auto& q = pose.orientation;
    return {{"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

namespace {

constexpr const char* accepted_forms =
    "expected [x, y, z, qx, qy, qz, qw] or {position: [x, y, z], orientation: [x, y, z, w]}";

double finite_number(const nlohmann::json& value, const std::string& key) {
    if (!value.is_number()) throw PoseError(key, "expected a number");
    const double number = value.get<double>();
    if (!std::isfinite(number)) throw PoseError(key, "must be finite");
    return number;
}

// `count` numbers from an array of that size or from an object with the members `names` (missing ones are
// `fallback`'s, as the dataset's maps allow).
template <std::size_t count>
std::array<double, count> numbers(const nlohmann::json& value, const std::string& key,
                                  const std::array<const char*, count>& names,
                                  const std::array<double, count>& fallback, const char* form) {
    std::array<double, count> out = fallback;
    if (value.is_array()) {
        if (value.size() != count) throw PoseError(key, std::string("expected ") + form);
        for (std::size_t i = 0; i < count; ++i) out[i] = finite_number(value[i], key);
    } else if (value.is_object()) {
        for (const auto& entry : value.items()) {
            const std::string& member = entry.key();
            const nlohmann::json& item = entry.value();
            const auto* const name =
                std::find_if(names.begin(), names.end(), [&](const char* n) { return member == n; });
            if (name == names.end()) throw PoseError(key + "." + member, std::string("not part of ") + form);
            out[static_cast<std::size_t>(name - names.begin())] = finite_number(item, key + "." + member);
        }
    } else {
        throw PoseError(key, std::string("expected ") + form);
    }
    return out;
}

Pose make_pose(const std::array<double, 3>& p, const std::array<double, 4>& q, const std::string& key) {
    const auto orientation = unit_quaternion(Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
    if (!orientation) throw PoseError(key, "must be a non-zero quaternion");
    return {{p[0], p[1], p[2]}, *orientation};
}

}  // namespace

Pose pose_from_json(const nlohmann::json& value, const std::string& key) {
    if (value.is_array()) {
        if (value.size() != 7) throw PoseError(key, accepted_forms);
        std::array<double, 7> v{};
        for (std::size_t i = 0; i < 7; ++i) v[i] = finite_number(value[i], key);
        return make_pose({v[0], v[1], v[2]}, {v[3], v[4], v[5], v[6]}, key);
    }
    if (!value.is_object()) throw PoseError(key, accepted_forms);
    std::array<double, 3> position{0, 0, 0};
    std::array<double, 4> orientation{0, 0, 0, 1};
    for (const auto& [member, item] : value.items()) {
        if (member == "position") {
            position = numbers<3>(item, key + ".position", {"x", "y", "z"}, {0, 0, 0}, "[x, y, z]");
        } else if (member == "orientation") {
            orientation = numbers<4>(item, key + ".orientation", {"x", "y", "z", "w"}, {0, 0, 0, 1}, "[x, y, z, w]");
        } else {
            throw PoseError(key + "." + member, "unknown; a pose has a position and an orientation");
        }
    }
    return make_pose(position, orientation, key + ".orientation");
}

Pose pose_from_text(const std::string& text, const std::string& key) {
    std::string spaced = text;
    for (char& c : spaced) {
        if (c == ',') c = ' ';
    }
    std::istringstream stream(spaced);
    std::array<double, 7> v{};
    for (double& value : v) {
        if (!(stream >> value)) throw PoseError(key, "expected \"x y z qx qy qz qw\", got \"" + text + "\"");
        if (!std::isfinite(value)) throw PoseError(key, "must be finite: \"" + text + "\"");
    }
    std::string rest;
    if (stream >> rest) throw PoseError(key, "expected 7 numbers, got more: \"" + text + "\"");
    return make_pose({v[0], v[1], v[2]}, {v[3], v[4], v[5], v[6]}, key);
}

}  // namespace grasp::geometry
