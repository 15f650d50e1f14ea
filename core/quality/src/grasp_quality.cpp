#include <grasp/quality/grasp_quality.hpp>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>
#include <cstdio>
#include <random>

namespace grasp::quality {

namespace {

// Two unit tangents completing the normal to a right-handed frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangents(const Eigen::Vector3d& normal) {
    const Eigen::Vector3d helper = std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d t1 = normal.cross(helper).normalized();
    return {t1, normal.cross(t1)};
}

// qhull reports through a FILE; its messages are not ours to print, the exit code is.
FILE* quiet() {
    static FILE* sink = std::fopen("/dev/null", "w");
    return sink;
}

}  // namespace

std::vector<Wrench> primitive_wrenches(const std::vector<Contact>& contacts, const ContactModel& model,
                                       const Frame& frame) {
    std::vector<Wrench> wrenches;
    const int edges = std::max(model.cone_edges, 3);
    wrenches.reserve(contacts.size() * static_cast<std::size_t>(edges) * (model.soft_finger ? 2 : 1));
    const double length = frame.characteristic_length_m;
    for (const Contact& c : contacts) {
        const Eigen::Vector3d n = c.normal.normalized();
        const auto [t1, t2] = tangents(n);
        const Eigen::Vector3d arm = c.position - frame.centre_of_mass;
        const Eigen::Vector3d torsion = model.torsion_m * model.friction * n;
        for (int i = 0; i < edges; ++i) {
            const double angle = 2.0 * M_PI * i / edges;
            // The finger pushes into the object, against its outward normal, within the cone.
            const Eigen::Vector3d force = -n + model.friction * (std::cos(angle) * t1 + std::sin(angle) * t2);
            const Eigen::Vector3d torque = arm.cross(force);
            if (model.soft_finger) {
                for (const double sign : {1.0, -1.0}) {
                    Wrench w;
                    w << force, (torque + sign * torsion) / length;
                    wrenches.push_back(w);
                }
            } else {
                Wrench w;
                w << force, torque / length;
                wrenches.push_back(w);
            }
        }
    }
    return wrenches;
}

Quality evaluate(const std::vector<Wrench>& wrenches) {
    Quality quality;
    if (wrenches.size() < 7) {
        quality.why = "fewer than 7 wrenches cannot enclose the origin in 6-D";
        return quality;
    }
    std::vector<coordT> points;
    points.reserve(wrenches.size() * 6);
    for (const Wrench& w : wrenches) points.insert(points.end(), w.data(), w.data() + 6);
    qhT state;
    qhT* qh = &state;
    qh_zero(qh, quiet());
    char options[] = "qhull Qt";
    const int status =
        qh_new_qhull(qh, 6, static_cast<int>(wrenches.size()), points.data(), False, options, nullptr, quiet());
    if (status != 0) {
        quality.why =
            "the wrenches span fewer than 6 dimensions (two hard contacts cannot resist torque about "
            "the line between them)";
    } else {
        double nearest = std::numeric_limits<double>::infinity();
        facetT* facet;
        FORALLfacets {
            nearest = std::min(nearest, -facet->offset);  // the origin's distance to the facet's plane, inside > 0
        }
        qh_getarea(qh, qh->facet_list);
        quality.volume = qh->totvol;
        if (nearest > 1e-12) {
            quality.force_closure = true;
            quality.epsilon = nearest;
        } else {
            quality.why = "the origin is not inside the grasp wrench space: some wrench cannot be resisted";
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int long_blocks = 0, long_bytes = 0;
    qh_memfreeshort(qh, &long_blocks, &long_bytes);
    return quality;
}

namespace {

// A face of a contact's prism: its vertices `base` and `others` (`dim` of them span it), as indices of the prism's
// vertices in primitive_wrenches' order (edge i: 2i with plus, 2i + 1 with minus torsion).
struct PrismFace {
    int base;
    std::array<int, 3> others;
    int dim;
};

std::vector<PrismFace> prism_faces(int edges) {
    auto v = [edges](int i, int sign) { return 2 * (i % edges) + sign; };
    std::vector<PrismFace> faces{{v(0, 0), {v(1, 0), v(2, 0), v(0, 1)}, 3}};
    for (int sign = 0; sign < 2; ++sign) faces.push_back({v(0, sign), {v(1, sign), v(2, sign), 0}, 2});
    for (int i = 0; i < edges; ++i) faces.push_back({v(i, 0), {v(i + 1, 0), v(i, 1), 0}, 2});
    for (int i = 0; i < edges; ++i) {
        for (int sign = 0; sign < 2; ++sign) faces.push_back({v(i, sign), {v(i + 1, sign), 0, 0}, 1});
        faces.push_back({v(i, 0), {v(i, 1), 0, 0}, 1});
    }
    return faces;
}

// Orthonormal directions, grown one vector at a time; a vector within `tolerance` of their span adds nothing.
class Span {
public:
    explicit Span(double tolerance) : tolerance_(tolerance) {}
    void add(Wrench v) {
        if (rank_ == 6) return;
        for (int i = 0; i < rank_; ++i) v -= basis_[i].dot(v) * basis_[i];
        const double norm = v.norm();
        if (norm > tolerance_) basis_[rank_++] = v / norm;
    }
    void add_all(const Span& other) {
        for (int i = 0; i < other.rank_; ++i) add(other.basis_[i]);
    }
    int rank() const { return rank_; }
    // A unit vector orthogonal to a rank-5 span.
    Wrench normal() const {
        Wrench best = Wrench::Zero();
        for (int axis = 0; axis < 6; ++axis) {
            Wrench v = Wrench::Unit(axis);
            for (int i = 0; i < rank_; ++i) v -= basis_[i].dot(v) * basis_[i];
            if (v.squaredNorm() > best.squaredNorm()) best = v;
        }
        return best.normalized();
    }

private:
    double tolerance_;
    std::array<Wrench, 6> basis_;
    int rank_ = 0;
};

}  // namespace

double two_contact_epsilon(const Contact& a, const Contact& b, const ContactModel& model, const Frame& frame) {
    if (!model.soft_finger) return 0.0;
    const std::vector<Wrench> w = primitive_wrenches({a, b}, model, frame);
    const int per_contact = static_cast<int>(w.size() / 2);
    double scale = 0.0;
    for (const Wrench& x : w) scale = std::max(scale, x.norm());
    const double tolerance = 1e-9 * std::max(scale, 1.0);
    Span all(tolerance);
    for (std::size_t k = 1; k < w.size() && all.rank() < 6; ++k) all.add(w[k] - w[0]);
    if (all.rank() < 6) return 0.0;  // a flat hull encloses nothing

    const std::vector<PrismFace> faces = prism_faces(per_contact / 2);
    // Each face's directions, made orthonormal once per contact rather than once per pair.
    auto spans_of = [&](int first) {
        std::vector<Span> spans;
        spans.reserve(faces.size());
        for (const PrismFace& f : faces) {
            Span span(tolerance);
            for (int i = 0; i < f.dim; ++i) span.add(w[first + f.others[i]] - w[first + f.base]);
            spans.push_back(span);
        }
        return spans;
    };
    const std::vector<Span> spans_a = spans_of(0);
    const std::vector<Span> spans_b = spans_of(per_contact);
    double epsilon = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < faces.size(); ++i) {
        for (std::size_t j = 0; j < faces.size(); ++j) {
            // A facet spans 5 dimensions; both whole prisms together span 6 once the hull is full (checked above).
            const int dims = faces[i].dim + faces[j].dim;
            if (dims < 4 || dims == 6) continue;
            Span span = spans_a[i];
            span.add_all(spans_b[j]);
            span.add(w[per_contact + faces[j].base] - w[faces[i].base]);
            if (span.rank() != 5) continue;
            const Wrench u = span.normal();
            const double offset = u.dot(w[faces[i].base]);
            double above = -std::numeric_limits<double>::infinity();
            double below = std::numeric_limits<double>::infinity();
            for (const Wrench& x : w) {
                const double d = u.dot(x) - offset;
                above = std::max(above, d);
                below = std::min(below, d);
                if (above > tolerance && below < -tolerance) break;  // the plane cuts the hull: no facet
            }
            if (above <= tolerance) {
                epsilon = std::min(epsilon, offset);  // outward normal u
            } else if (below >= -tolerance) {
                epsilon = std::min(epsilon, -offset);  // outward normal -u
            }
            if (epsilon <= 1e-12) return 0.0;
        }
    }
    return std::isfinite(epsilon) ? epsilon : 0.0;
}

bool antipodal(const Contact& a, const Contact& b, double friction) {
    const Eigen::Vector3d line = b.position - a.position;
    if (!(line.norm() > 0.0)) return false;
    const Eigen::Vector3d u = line.normalized();
    const double cos_limit = std::cos(std::atan(friction));
    // The finger at a pushes along u, the one at b along -u; each must be within its cone about -normal.
    return u.dot(-a.normal.normalized()) >= cos_limit && (-u).dot(-b.normal.normalized()) >= cos_limit;
}

double probability_of_force_closure(const std::vector<Contact>& contacts, const ContactModel& model, const Frame& frame,
                                    const Noise& noise) {
    if (noise.samples <= 0) return 0.0;
    std::mt19937_64 random(noise.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    auto jitter = [&](double sigma) {
        Eigen::Vector3d v;
        for (int k = 0; k < 3; ++k) v[k] = sigma * gauss(random);  // in order: the seed fixes the result
        return v;
    };
    int closed = 0;
    for (int s = 0; s < noise.samples; ++s) {
        std::vector<Contact> perturbed = contacts;
        for (Contact& c : perturbed) {
            c.position += jitter(noise.position_m);
            c.normal = (c.normal.normalized() + jitter(noise.normal_rad)).normalized();
        }
        ContactModel m = model;
        m.friction = std::max(0.0, model.friction * (1.0 + noise.friction * gauss(random)));
        if (evaluate(primitive_wrenches(perturbed, m, frame)).force_closure) ++closed;
    }
    return static_cast<double>(closed) / noise.samples;
}

}  // namespace grasp::quality
