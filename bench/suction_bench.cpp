// The suction sampler's throughput on one core (surface samples and candidates per second, with the share of each
// verdict), on the support bracket (704 triangles, shipped) and a 16 k-triangle YCB object (from ../shared/data when
// present). Its cost is ray casting (24 lip rays a turn, and the body's clearance), so the reference is the ray cast
// without the BVH: every triangle tried for each ray, on the same rays, which must give the same hits.
//   build/bin/suction_bench [CONFIGS [SHARED_DATA]]
#include "reference_geometry.hpp"
#include "suction_sampler.hpp"

#include <grasp/scene/scene_files.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

const char* verdict_name(suction::Verdict verdict) {
    switch (verdict) {
    case suction::Verdict::grasp:
        return "grasp";
    case suction::Verdict::no_seal:
        return "no seal";
    case suction::Verdict::collides:
        return "body collides";
    case suction::Verdict::too_heavy:
        return "too heavy";
    default:
        return "below quality";
    }
}

}  // namespace

int main(int argc, char** argv) {
    const fs::path configs = argc > 1 ? argv[1] : "configs";
    const fs::path shared = argc > 2 ? argv[2] : "../shared/data";
    std::vector<std::pair<std::string, grasp::scene::Mesh>> objects;
    objects.emplace_back("support bracket",
                         grasp::scene::read_mesh(configs / "scenes/support_bracket_table/support_bracket.stl", 0.1));
    const fs::path ycb = shared / "meshes/ycb/005_tomato_soup_can_textured.obj";
    if (fs::exists(ycb)) {
        objects.emplace_back("YCB tomato soup can", grasp::scene::read_mesh(ycb));
    } else {
        std::printf("(%s is not here: the 16 k-triangle case is skipped)\n", ycb.c_str());
    }
    int disagreements = 0;
    for (const auto& [name, mesh] : objects) {
        const suction::Cup cup;  // a 20 mm round cup, 60 kPa
        suction::Settings settings;
        settings.turns = 1;
        const suction::Sampler sampler(mesh.vertices, mesh.triangles, cup, settings);
        std::mt19937_64 random(1);
        std::vector<suction::Grasp> grasps;
        std::map<suction::Verdict, int> verdicts;
        const int samples = 20000;
        auto start = Clock::now();
        for (int i = 0; i < samples; ++i) ++verdicts[sampler.sample(random, 0.0, grasps)];
        const double sampling_s = seconds_since(start);
        std::printf("\n%s, %zu triangles, 20 mm cup: %d surface samples in %.3f s: %.0f samples/s, %.0f candidates/s;",
                    name.c_str(), mesh.triangles.size() / 3, samples, sampling_s, samples / sampling_s,
                    static_cast<double>(grasps.size()) / sampling_s);
        for (const auto& [verdict, count] : verdicts) {
            std::printf(" %s %.1f%%", verdict_name(verdict), 100.0 * count / samples);
        }
        std::printf("\n");

        // The sampler's kind of ray: from 5 cm outside a surface point, inward along its normal.
        const grasp::geometry::MeshSurface surface(mesh.vertices, mesh.triangles);
        const grasp::geometry::MeshBvh bvh(mesh.vertices, mesh.triangles);
        std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> rays;
        std::mt19937_64 ray_random(2);
        const int ray_count = 5000;
        for (int i = 0; i < ray_count; ++i) {
            const auto s = surface.sample(ray_random);
            rays.emplace_back(s.point + 0.05 * s.normal, -s.normal);
        }
        std::vector<std::optional<double>> fast(rays.size()), slow(rays.size());
        start = Clock::now();
        for (std::size_t i = 0; i < rays.size(); ++i) {
            const auto hit = bvh.first_hit(rays[i].first, rays[i].second);
            if (hit) fast[i] = hit->distance;
        }
        const double bvh_s = seconds_since(start);
        start = Clock::now();
        for (std::size_t i = 0; i < rays.size(); ++i) {
            slow[i] = grasp::reference::nearest_hit(mesh.vertices, mesh.triangles, rays[i].first, rays[i].second);
        }
        const double every_triangle_s = seconds_since(start);
        int differ = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            differ += fast[i].has_value() != slow[i].has_value() || (fast[i] && std::abs(*fast[i] - *slow[i]) > 1e-9);
        }
        disagreements += differ;
        std::printf("  ray casts, %d rays: BVH %.2f us a ray, every triangle %.2f us a ray; ratio %.0fx; %s\n",
                    ray_count, 1e6 * bvh_s / ray_count, 1e6 * every_triangle_s / ray_count, every_triangle_s / bvh_s,
                    differ == 0 ? "the same hits" : (std::to_string(differ) + " rays hit differently").c_str());
    }
    return disagreements == 0 ? 0 : 1;
}
