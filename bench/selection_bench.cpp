// selection_bench [--quick]: run-time grasp selection (Run-GPT, the median of repeated selections) with the cascade
// of Snippet 4.11 plus workspace and collision, UR5 IK on the candidate and its approach, and a 10^6-point scene
// voxelised per request; on 1 and 2 threads. In the same process, the naive reference: every heuristic on every
// candidate, KDL's LMA for IK, PCL's CropBox per finger box. Then IK alone on reachable UR5 targets, against KDL.
// Figures: docs/performance.md.
#include "ik_solver.hpp"
#include "scene_index.hpp"

#include <grasp/dataset/sample_candidates.hpp>
#include <grasp/geometry/pose.hpp>
#include <grasp/selection/selector.hpp>
#include <grasp/util/installation.hpp>
#include <grasp/util/logging.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>

using namespace grasp;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

const geometry::Pose object_in_world{{0.45, 0.1, 0.02}, Eigen::Quaterniond::Identity()};
const geometry::Pose tcp_in_world{{0.3, 0.2, 0.4}, Eigen::Quaterniond(0, 1, 0, 0)};  // pointing down
const double leaf = 0.005;

// Grasps from above on a 20 cm object, tilted up to 40°, yawed anywhere; a two-finger gripper 4 -> 2 cm.
std::vector<dataset::Candidate> make_candidates(std::size_t count, uint32_t seed) {
    dataset::CandidateSampling sampling;
    sampling.prototype.method_type = 3;
    sampling.prototype.gripper_type = 1;
    sampling.prototype.gripper_parameters = {100, 0.05, 0.04, 0.02, 0.04, 3};
    sampling.prototype.dofs = {0.02};
    sampling.low = {-0.1, -0.1, 0.0};
    sampling.high = {0.1, 0.1, 0.12};
    sampling.from_above_max_tilt_deg = 40;
    return dataset::sample_candidates(count, seed, sampling);
}

// 10^6 points: a table top at z = 0 and boxes of clutter around the object (which is left out, as if segmented).
std::vector<float> synthetic_scene(std::size_t count) {
    std::mt19937 random(21);
    std::uniform_real_distribution<float> unit(0.f, 1.f);
    std::vector<float> xyz;
    xyz.reserve(count * 3);
    for (std::size_t i = 0; i < count; ++i) {
        if (i % 4 == 0) {  // clutter: 6 boxes of 8 x 8 x 10 cm around the object
            const int box = static_cast<int>(i / 4 % 6);
            const float cx = 0.45f + 0.18f * std::cos(static_cast<float>(box)),
                        cy = 0.1f + 0.18f * std::sin(static_cast<float>(box));
            xyz.insert(xyz.end(),
                       {cx + 0.08f * (unit(random) - 0.5f), cy + 0.08f * (unit(random) - 0.5f), 0.1f * unit(random)});
        } else {
            xyz.insert(xyz.end(),
                       {0.15f + 0.6f * unit(random), -0.2f + 0.6f * unit(random), 0.0005f * (unit(random) - 0.5f)});
        }
    }
    return xyz;
}

const char* const finger_boxes = R"(  collisions:
    gripper_tcp_frame: gripper
    shapes:
      0_box: {position: {x: 0, y: 0.0055, z: 0.011}, orientation: {x: 0, y: 0, z: 0, w: 1}, dimension: {x: 0.02, y: 0.011, z: 0.022}}
      1_box: {position: {x: 0, y: -0.0055, z: 0.011}, orientation: {x: 0, y: 0, z: 0, w: 1}, dimension: {x: 0.02, y: 0.011, z: 0.022}}
)";

fs::path write_cascade(const fs::path& folder) {
    const fs::path file = folder / "cascade.yaml";
    std::ofstream(file)
        << "0_depth: {weight: 1, distance_threshold: 2}\n"
           "1_roll: {weight: 150, min_angle_threshold: -35, max_angle_threshold: 35}\n"
           "2_joints: {chain_start: base_link, chain_end: gripper_urdf, insist: 10,\n"
           "           urdf_param: robots/ur5_with_gripper.urdf}\n"
           "3_workspace: {ws_base_frame: picking_box_center, min_polar_threshold: -70, max_polar_threshold: 70,\n"
           "              max_radius_threshold: 0.55}\n"
           "4_collision:\n  collision_threshold: 5\n"
           "  voxel_grid_filter: {activate: true, leaf_sizes: [0.005, 0.005, 0.005]}\n"
        << finger_boxes;
    return file;
}

struct Timing {
    double median_ms;
    std::string best;
};

Timing run_gpt(selection::Selector& selector, selection::Request request, std::size_t threads, int repeats) {
    request.threads = threads;
    std::vector<double> times;
    std::string best;
    for (int r = 0; r < repeats; ++r) {
        const auto start = Clock::now();
        const selection::Answer answer = selector.select(request);
        times.push_back(seconds_since(start) * 1e3);
        best = answer.best() ? answer.best()->id : "none";
    }
    std::sort(times.begin(), times.end());
    return {times[times.size() / 2], best};
}

// The naive reference, as the thesis' pipeline would do it: every stage on every candidate, KDL LMA with random
// restarts for IK, the cloud voxelised with PCL and cropped with one CropBox per finger box.
struct Reference {
    joints::KinematicChain chain;
    KDL::ChainIkSolverPos_LMA lma;
    Reference(joints::KinematicChain c) : chain(std::move(c)), lma(chain.kdl(), 1e-5, 500) {}

    bool reachable(const Eigen::Isometry3d& target, std::mt19937_64& random, Eigen::VectorXd* solution = nullptr) {
        KDL::Frame goal;
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) goal.M(r, c) = target.linear()(r, c);
            goal.p(r) = target.translation()(r);
        }
        // A budget of restarts, not of time: a loaded machine must not change the reference's answer either.
        KDL::JntArray seed(static_cast<unsigned>(chain.dof())), out(static_cast<unsigned>(chain.dof()));
        for (int attempt = 0; attempt <= 10; ++attempt) {
            for (unsigned j = 0; j < chain.dof(); ++j)
                seed(j) = attempt == 0 ? 0.0 : std::uniform_real_distribution<double>(-M_PI, M_PI)(random);
            if (lma.CartToJnt(seed, goal, out) < 0) continue;
            bool within = true;
            for (unsigned j = 0; j < chain.dof(); ++j) {
                const auto& limit = chain.limits()[j];
                within = within && (!limit.bounded || (out(j) >= limit.lower && out(j) <= limit.upper));
            }
            if (!within) continue;
            if (solution) {
                solution->resize(static_cast<Eigen::Index>(chain.dof()));
                for (unsigned j = 0; j < chain.dof(); ++j) (*solution)(j) = out(j);
            }
            return true;
        }
        return false;
    }

    // Returns the best id; `voxel_seconds` is the per-request part, `loop_seconds` the per-candidate part.
    std::string select(const std::vector<dataset::Candidate>& candidates, const std::vector<float>& scene,
                       double& voxel_seconds, double& loop_seconds) {
        const auto start = Clock::now();
        auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
        for (std::size_t i = 0; i + 2 < scene.size(); i += 3) cloud->push_back({scene[i], scene[i + 1], scene[i + 2]});
        pcl::VoxelGrid<pcl::PointXYZ> grid;
        grid.setInputCloud(cloud);
        grid.setLeafSize(leaf, leaf, leaf);
        auto filtered = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
        grid.filter(*filtered);
        voxel_seconds = seconds_since(start);
        const auto loop_start = Clock::now();
        std::mt19937_64 random(5);
        double best_cost = std::numeric_limits<double>::infinity();
        std::string best = "none";
        const Eigen::Isometry3d tcp = tcp_in_world.isometry(),
                                box_frame = Eigen::Isometry3d(Eigen::Translation3d(0.45, 0.1, 0.0));
        for (const dataset::Candidate& c : candidates) {
            const Eigen::Isometry3d world = object_in_world.isometry() * c.pose.isometry();
            const double depth = std::abs((tcp.inverse() * world.translation()).z());
            const double roll = geometry::radians_to_degrees(
                geometry::to_zyx(Eigen::Quaterniond(tcp.linear().transpose() * world.linear())).roll);
            bool keep = depth <= 2 && roll >= -35 && roll <= 35;
            const Eigen::Isometry3d approach = Eigen::Translation3d(-0.1 * world.linear().col(2)) * world;
            for (const Eigen::Vector3d p : {world.translation(), approach.translation()}) {
                const Eigen::Vector3d local = box_frame.inverse() * p;
                const double polar =
                    geometry::radians_to_degrees(std::acos(std::clamp(local.z() / local.norm(), -1.0, 1.0)));
                keep = keep && local.norm() <= 0.55 && polar <= 70;
            }
            Eigen::VectorXd q;
            keep = reachable(world, random, &q) && keep;
            keep = reachable(approach, random) && keep;
            std::size_t inside = 0;
            for (const double side : {1.0, -1.0}) {  // the two swept finger boxes, as in the plugin
                pcl::CropBox<pcl::PointXYZ> crop;
                crop.setInputCloud(filtered);
                crop.setMin(Eigen::Vector4f(-0.01f, -0.0055f - 0.005f, 0.f, 1.f));
                crop.setMax(Eigen::Vector4f(0.01f, 0.0055f + 0.005f, 0.022f, 1.f));
                const Eigen::Isometry3d placed = world * Eigen::Translation3d(0, side * (0.0055 + 0.015), 0);
                crop.setTranslation(placed.translation().cast<float>());
                // CropBox turns by Rz(yaw) Ry(pitch) Rx(roll), given as (roll, pitch, yaw).
                const Eigen::Vector3d ypr = placed.linear().eulerAngles(2, 1, 0);
                crop.setRotation(Eigen::Vector3f(static_cast<float>(ypr[2]), static_cast<float>(ypr[1]),
                                                 static_cast<float>(ypr[0])));
                pcl::PointCloud<pcl::PointXYZ> out;
                crop.filter(out);
                inside += out.size();
            }
            keep = keep && inside <= 5;
            const double cost = depth + std::abs(roll) / 150.0;
            if (keep && cost < best_cost) {
                best_cost = cost;
                best = c.id;
            }
        }
        loop_seconds = seconds_since(loop_start);
        return best;
    }
};

// Voxelising (5 mm) and indexing a scene, against PCL's VoxelGrid alone.
void voxel_filters(const std::string& name, const std::vector<float>& scene) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (std::size_t i = 0; i + 2 < scene.size(); i += 3) cloud->push_back({scene[i], scene[i + 1], scene[i + 2]});
    std::vector<double> ours, pcl_times;
    std::size_t our_count = 0, pcl_count = 0;
    for (int r = 0; r < 5; ++r) {
        auto start = Clock::now();
        const collision::SceneIndex index(scene, 0.01, Eigen::Vector3d::Constant(leaf));
        ours.push_back(seconds_since(start) * 1e3);
        our_count = index.size();
        start = Clock::now();
        pcl::VoxelGrid<pcl::PointXYZ> grid;
        grid.setInputCloud(cloud);
        grid.setLeafSize(leaf, leaf, leaf);
        pcl::PointCloud<pcl::PointXYZ> out;
        grid.filter(out);
        pcl_times.push_back(seconds_since(start) * 1e3);
        pcl_count = out.size();
    }
    std::sort(ours.begin(), ours.end());
    std::sort(pcl_times.begin(), pcl_times.end());
    std::printf(
        "voxel filter 5 mm, %s: index with voxels %.1f ms (%zu voxels); PCL VoxelGrid alone %.1f ms (%zu); ratio %.1fx "
        "(medians of 5)\n",
        name.c_str(), ours[2], our_count, pcl_times[2], pcl_count, pcl_times[2] / ours[2]);
}

void ik_alone(const joints::KinematicChain& chain, int targets) {
    joints::IkOptions options;
    const joints::IkSolver solver(chain, options);
    Reference reference(chain);
    std::mt19937_64 random(9);
    std::vector<Eigen::Isometry3d> goals;
    for (int t = 0; t < targets; ++t) {
        Eigen::VectorXd q(6);
        for (int j = 0; j < 6; ++j) q(j) = std::uniform_real_distribution<double>(-M_PI, M_PI)(random);
        goals.push_back(chain.forward(q));
    }
    int solved = 0;
    auto start = Clock::now();
    for (int t = 0; t < targets; ++t)
        solved += solver.solve(goals[t], solver.middle(), static_cast<uint64_t>(t)).solution.has_value();
    const double ours = seconds_since(start) / targets;
    int kdl_solved = 0;
    start = Clock::now();
    for (int t = 0; t < targets; ++t) kdl_solved += reference.reachable(goals[t], random);
    const double kdl = seconds_since(start) / targets;
    std::printf(
        "IK alone, UR5, %d reachable targets: ours %.1f %% solved, mean %.1f us; "
        "KDL LMA (11 restarts) %.1f %%, mean %.1f us; ratio %.1fx\n",
        targets, 100.0 * solved / targets, ours * 1e6, 100.0 * kdl_solved / targets, kdl * 1e6, kdl / ours);
}

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
    configure_logging(spdlog::level::warn);
    const fs::path folder = fs::temp_directory_path() / ("grasp-selection-bench-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    const auto catalog = plugins::Catalog::scan(plugins::find_plugin_files({installation::builtin_plugin_dir()}),
                                                std::chrono::seconds(10), installation::probe_helper());
    selection::Selector selector(selection::load_cascade(write_cascade(folder), catalog));
    const auto chain = joints::KinematicChain::from_urdf(installation::configs_dir() / "robots/ur5_with_gripper.urdf",
                                                         "base_link", "gripper_urdf");
    ik_alone(chain, quick ? 200 : 1000);

    std::vector<std::pair<std::string, std::vector<float>>> scenes{{"synthetic 10^6 points", synthetic_scene(1000000)}};
    const fs::path real = "../shared/data/clouds/table_scene_mug_stereo_textured.pcd";
    if (fs::exists(real)) {
        pcl::PointCloud<pcl::PointXYZ> cloud;
        pcl::io::loadPCDFile(real.string(), cloud);
        std::vector<float> xyz;
        for (const auto& p : cloud) {
            if (std::isfinite(p.x))
                xyz.insert(xyz.end(), {p.x + 0.45f, p.y + 0.1f, p.z - 1.0f});  // the table near z = 0
        }
        scenes.emplace_back("real " + real.filename().string() + " (" + std::to_string(xyz.size() / 3) + " points)",
                            std::move(xyz));
    } else {
        std::printf("(%s is absent: the real-cloud run is skipped)\n", real.string().c_str());
    }
    for (const auto& [name, scene] : scenes) voxel_filters(name, scene);
    Reference reference(chain);
    const int repeats = quick ? 3 : 7;
    int disagreements = 0;
    for (const auto& [name, scene] : scenes) {
        const grasp_point_cloud_view view{scene.data(), scene.size() / 3, 3 * sizeof(float), nullptr, 0, ""};
        for (const std::size_t count : {std::size_t{1000}, std::size_t{10000}}) {
            const auto candidates = make_candidates(count, 3);
            selection::Request request;
            request.dataset = std::make_shared<const selection::PreparedDataset>(dataset::Dataset{candidates, {}});
            request.object_in_world = object_in_world;
            request.tcp_in_world = tcp_in_world;
            request.frames.push_back({"picking_box_center", "", {{0.45, 0.1, 0.0}, Eigen::Quaterniond::Identity()}});
            request.scene_cloud = &view;
            const Timing one = run_gpt(selector, request, 1, repeats);
            const Timing two = run_gpt(selector, request, 2, repeats);
            // The reference on a sample (it is slow), extrapolated linearly to the full count.
            const std::size_t sample = std::min<std::size_t>(count, quick ? 50 : 200);
            double voxel_s = 0.0, loop_s = 0.0;
            const std::vector<dataset::Candidate> head(candidates.begin(),
                                                       candidates.begin() + static_cast<std::ptrdiff_t>(sample));
            const std::string reference_best = reference.select(head, scene, voxel_s, loop_s);
            // Both on the sample: the same best, or the figures compare different work.
            selection::Request on_sample = request;
            on_sample.dataset = std::make_shared<const selection::PreparedDataset>(dataset::Dataset{head, {}});
            const std::string engine_best = run_gpt(selector, on_sample, 1, 1).best;
            const bool same = engine_best == reference_best;
            disagreements += !same;
            const double extrapolated_ms =
                (voxel_s + loop_s * static_cast<double>(count) / static_cast<double>(sample)) * 1e3;
            std::printf(
                "%s, N = %5zu: Run-GPT median %.2f ms (1 thread), %.2f ms (2 threads), best %s; naive reference: "
                "voxelising %.1f ms + %zu candidates %.1f ms, extrapolated to %zu: %.0f ms; ratio %.0fx (1 thread); "
                "on the %zu-candidate sample %s\n",
                name.c_str(), count, one.median_ms, two.median_ms, one.best.c_str(), voxel_s * 1e3, sample,
                loop_s * 1e3, count, extrapolated_ms, extrapolated_ms / one.median_ms, sample,
                same ? ("both choose " + engine_best).c_str()
                     : ("THEY DIFFER: Run-GPT " + engine_best + ", the reference " + reference_best).c_str());
        }
    }
    fs::remove_all(folder);
    if (disagreements > 0) std::printf("%d run(s) where Run-GPT and the reference chose differently\n", disagreements);
    return disagreements > 0 ? 1 : 0;
}
