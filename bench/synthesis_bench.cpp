// The antipodal sampler's throughput on one core, with ε computed for every contact pair, against the reference
// that builds a qhull hull per pair, in the same process on the same samples: the support bracket (704 triangles,
// shipped) and a 16 k-triangle YCB object (from ../shared/data when present). Also the force-closure rate and the
// ε distribution per object, and the hull's and the prisms' ε compared pair by pair. Prints the figures in
// docs/performance.md.
#include "antipodal_sampler.hpp"

#include <grasp/scene/scene_files.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace {

struct Object {
    std::string name;
    fs::path mesh;
    double scale;
};

struct Pass {
    double seconds = 0.0;
    int samples = 0;
    antipodal::Evaluation evaluation;
    std::vector<antipodal::Grasp> grasps;
};

Pass run(const antipodal::Sampler& sampler, int samples) {
    Pass pass;
    std::mt19937_64 random(1);
    const auto start = std::chrono::steady_clock::now();
    for (; pass.samples < samples; ++pass.samples) sampler.sample(random, 0.0, pass.grasps, pass.evaluation);
    pass.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return pass;
}

const char* verdict_name(antipodal::Verdict v) {
    switch (v) {
    case antipodal::Verdict::grasp:
        return "grasp";
    case antipodal::Verdict::no_partner:
        return "no partner";
    case antipodal::Verdict::too_wide:
        return "too wide";
    case antipodal::Verdict::too_narrow:
        return "too narrow";
    case antipodal::Verdict::not_antipodal:
        return "not antipodal";
    case antipodal::Verdict::no_closure:
        return "no closure";
    case antipodal::Verdict::collides:
        return "collides";
    default:
        return "below quality";
    }
}

// Each approach checked is a candidate; so is each sample refused before its approaches (too wide, no closure...).
double evaluated_candidates(const Pass& pass) {
    const auto reached = std::count_if(pass.evaluation.verdicts.begin(), pass.evaluation.verdicts.end(), [](auto v) {
        return v == antipodal::Verdict::grasp || v == antipodal::Verdict::collides;
    });
    return static_cast<double>(pass.evaluation.approaches + pass.samples - reached);
}

double percentile(std::vector<double> values, double share) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    return values[static_cast<std::size_t>(share * static_cast<double>(values.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
    const fs::path configs = argc > 1 ? argv[1] : "configs";
    const fs::path shared = argc > 2 ? argv[2] : "../shared/data";
    std::vector<Object> objects{
        {"support bracket (704 triangles)", configs / "scenes/support_bracket_table/support_bracket.stl", 0.1}};
    const fs::path ycb = shared / "meshes/ycb/005_tomato_soup_can_textured.obj";
    if (fs::exists(ycb)) {
        objects.push_back({"YCB tomato soup can (16 k triangles)", ycb, 1.0});
    } else {
        std::printf("(%s is not here: the 16 k-triangle case is skipped)\n", ycb.c_str());
    }
    const antipodal::ParallelJaw gripper;  // 2F-85-like defaults
    for (const Object& object : objects) {
        const grasp::scene::Mesh mesh = grasp::scene::read_mesh(object.mesh, object.scale);
        antipodal::Settings fast;
        antipodal::Settings hull = fast;
        hull.epsilon_from_hull = true;
        const antipodal::Sampler sampler(mesh.vertices, mesh.triangles, gripper, fast);
        const antipodal::Sampler reference(mesh.vertices, mesh.triangles, gripper, hull);
        const Pass a = run(sampler, 20000);
        const Pass r = run(reference, 2000);
        std::printf("\n%s, %zu triangles, 2F-85-like gripper, mu %.2f, %d cone edges, %d approaches a pair\n",
                    object.name.c_str(), mesh.triangles.size() / 3, fast.contact.friction, fast.contact.cone_edges,
                    fast.approach_samples);
        std::map<antipodal::Verdict, int> verdicts;
        for (const auto v : a.evaluation.verdicts) ++verdicts[v];
        std::printf("  of %d surface samples:", a.samples);
        for (const auto& [v, count] : verdicts) std::printf(" %s %.1f%%,", verdict_name(v), 100.0 * count / a.samples);
        std::printf("\n");
        const int closed = a.evaluation.pairs - verdicts[antipodal::Verdict::no_closure];
        std::printf("  force closure: %d of %d antipodal pairs (%.1f%%)\n", closed, a.evaluation.pairs,
                    a.evaluation.pairs ? 100.0 * closed / a.evaluation.pairs : 0.0);
        std::vector<double> epsilons;
        for (const auto& g : a.grasps) epsilons.push_back(g.epsilon);
        std::printf("  epsilon of the %zu grasps: min %.4f, p10 %.4f, median %.4f, p90 %.4f, max %.4f\n",
                    epsilons.size(), percentile(epsilons, 0.0), percentile(epsilons, 0.1), percentile(epsilons, 0.5),
                    percentile(epsilons, 0.9), percentile(epsilons, 1.0));
        const double candidates_a = evaluated_candidates(a) / a.seconds;
        const double candidates_r = evaluated_candidates(r) / r.seconds;
        std::printf("  %-34s %10s %12s %14s\n", "", "samples/s", "eps pairs/s", "candidates/s");
        std::printf("  %-34s %10.0f %12.0f %14.0f\n", "prisms (the plugin)", a.samples / a.seconds,
                    a.evaluation.pairs / a.seconds, candidates_a);
        std::printf("  %-34s %10.0f %12.0f %14.0f\n", "qhull per pair (reference)", r.samples / r.seconds,
                    r.evaluation.pairs / r.seconds, candidates_r);
        std::printf("  ratio: %.1fx samples/s, %.1fx candidates/s\n", (a.samples / a.seconds) / (r.samples / r.seconds),
                    candidates_a / candidates_r);
        // The same first 2,000 samples give the same grasps and ε either way.
        std::size_t compared = 0;
        double worst = 0.0;
        const Pass a_head = run(sampler, 2000);
        for (std::size_t i = 0; i < std::min(a_head.grasps.size(), r.grasps.size()); ++i, ++compared) {
            worst = std::max(worst, std::abs(a_head.grasps[i].epsilon - r.grasps[i].epsilon));
        }
        std::printf("  same grasps both ways: %s (%zu and %zu); largest epsilon difference %.2g\n",
                    a_head.grasps.size() == r.grasps.size() ? "yes" : "NO", a_head.grasps.size(), r.grasps.size(),
                    worst);
    }
    return 0;
}
