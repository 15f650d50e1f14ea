// The plain methods that tests check the fast geometry against, and benchmarks time it against: every triangle tried
// in turn, nothing cached.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>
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

// Whether the segment from `a` to `b` meets the axis-aligned box of half extents `half` about the origin (the slabs).
inline bool segment_meets_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& half) {
    double near = 0.0, far = 1.0;
    const Eigen::Vector3d d = b - a;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-300) {
            if (std::abs(a[k]) > half[k]) return false;
            continue;
        }
        double t0 = (-half[k] - a[k]) / d[k], t1 = (half[k] - a[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
        if (near > far) return false;
    }
    return true;
}

// Whether the segment from `p` to `q` meets the triangle (a, b, c), its edges included.
inline bool segment_meets_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double dp = n.dot(p - a), dq = n.dot(q - a);
    if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0) || dp == dq) return false;
    const Eigen::Vector3d x = p + (dp / (dp - dq)) * (q - p);
    return n.dot((b - a).cross(x - a)) >= 0 && n.dot((c - b).cross(x - b)) >= 0 && n.dot((a - c).cross(x - c)) >= 0;
}

// Whether any triangle meets the box (centre, orthonormal axes as columns, half extents), by another route than the
// separating axes: a triangle and a box meet when one of the triangle's edges passes through the box or one of the
// box's twelve edges passes through the triangle.
inline bool any_triangle_meets_box(const std::vector<float>& v, const std::vector<uint32_t>& t,
                                   const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
                                   const Eigen::Vector3d& half) {
    auto at = [&](uint32_t i) {
        return Eigen::Vector3d(axes.transpose() * (Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]) - centre));
    };
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> box_edges;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d from((corner & 1) ? half.x() : -half.x(), (corner & 2) ? half.y() : -half.y(),
                                   (corner & 4) ? half.z() : -half.z());
        for (int k = 0; k < 3; ++k) {
            if (from[k] < 0) {
                Eigen::Vector3d to = from;
                to[k] = half[k];
                box_edges.emplace_back(from, to);
            }
        }
    }
    for (std::size_t f = 0; f + 2 < t.size(); f += 3) {
        const Eigen::Vector3d a = at(t[f]), b = at(t[f + 1]), c = at(t[f + 2]);
        if (segment_meets_box(a, b, half) || segment_meets_box(b, c, half) || segment_meets_box(c, a, half)) {
            return true;
        }
        for (const auto& [p, q] : box_edges) {
            if (segment_meets_triangle(p, q, a, b, c)) return true;
        }
    }
    return false;
}

}  // namespace grasp::reference
