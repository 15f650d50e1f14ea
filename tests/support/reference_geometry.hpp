// The plain methods that tests check the fast geometry against, and benchmarks time it against: every triangle tried
// in turn, nothing cached.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace grasp::reference {

// The nearest hit along the ray (distance in units of `direction`) by testing every triangle: the ray meets each
// triangle's plane, and the point is inside when it is on the inner side of all three edges.
inline std::optional<double> nearest_hit(const std::vector<float>& v, const std::vector<uint32_t>& t,
                                         const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    std::optional<double> best;
    auto at = [&](uint32_t i) { return Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
    for (std::size_t f = 0; f + 2 < t.size(); f += 3) {
        const Eigen::Vector3d a = at(t[f]), b = at(t[f + 1]), c = at(t[f + 2]);
        const Eigen::Vector3d n = (b - a).cross(c - a);
        if (std::abs(n.dot(d)) < 1e-15) continue;
        const double s = n.dot(a - o) / n.dot(d);
        if (s <= 0) continue;
        const Eigen::Vector3d x = o + s * d;
        if (n.dot((b - a).cross(x - a)) < 0 || n.dot((c - b).cross(x - b)) < 0 || n.dot((a - c).cross(x - c)) < 0)
            continue;
        if (!best || s < *best) best = s;
    }
    return best;
}

}  // namespace grasp::reference
