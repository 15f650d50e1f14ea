#include "plugin_harness.hpp"

#include <grasp/plugins/candidate_views.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace grasp;

namespace {

// A 2 x 2 x 2 cm cube centred on the origin, triangles wound counter-clockwise seen from outside.
struct Cube {
    std::vector<float> vertices;
    std::vector<uint32_t> triangles{0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                    2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    Cube() {
        for (int i = 0; i < 8; ++i)
            vertices.insert(vertices.end(),
                            {(i & 1) ? 0.01f : -0.01f, (i & 2) ? 0.01f : -0.01f, (i & 4) ? 0.01f : -0.01f});
    }
    grasp_mesh_view view() const { return {vertices.data(), 8, 3 * sizeof(float), triangles.data(), 12, "", "cube"}; }
};

struct SynthesisRun {
    grasp_status status;
    std::vector<dataset::Candidate> candidates;
    std::vector<double> progress;
};

SynthesisRun synthesize(const nlohmann::json& config, uint64_t seed, uint64_t count, bool cancelled = false) {
    SynthesisRun run{GRASP_OK, {}, {}};
    plugins::HostOptions options;
    options.on_progress = [&](double fraction, std::string_view) { run.progress.push_back(fraction); };
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, config, options);
    if (cancelled) instance->host().cancel();
    const Cube cube;
    const grasp_mesh_view mesh = cube.view();
    const grasp_synthesis_request request{sizeof(grasp_synthesis_request), 0, &mesh, "{}", seed, count, 0.0};
    plugins::CandidateCollector collector;
    run.status = instance->interface<grasp_synthesis_interface>(GRASP_SYNTHESIS_INTERFACE_ID)
                     .synthesize(instance->raw(), &request, collector.sink(), nullptr);
    run.candidates = std::move(collector.candidates());
    return run;
}

TEST(SurfaceSampler, PointsLieOnTheSurfaceAndApproachAlongTheInwardNormal) {
    const SynthesisRun run = synthesize({{"standoff", 0.0}}, 1, 300);
    ASSERT_EQ(run.status, GRASP_OK);
    ASSERT_EQ(run.candidates.size(), 300u);
    for (const auto& c : run.candidates) {
        const Eigen::Vector3d p = c.pose.position;
        EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 0.01, 1e-7) << "on a face of the cube";
        const Eigen::Vector3d approach = c.pose.orientation * Eigen::Vector3d::UnitZ();
        Eigen::Index axis;
        p.cwiseAbs().maxCoeff(&axis);
        Eigen::Vector3d inward = Eigen::Vector3d::Zero();
        inward[axis] = p[axis] > 0 ? -1.0 : 1.0;
        EXPECT_NEAR(approach.dot(inward), 1.0, 1e-6);
        EXPECT_EQ(c.method_type, 5);
        EXPECT_EQ(c.gripper_type, 3);
    }
}

TEST(SurfaceSampler, TheStandoffMovesTheTcpOut) {
    const SynthesisRun run = synthesize({{"standoff", 0.05}}, 2, 50);
    ASSERT_EQ(run.status, GRASP_OK);
    ASSERT_EQ(run.candidates.size(), 50u) << "an empty answer would pass the loop below";
    for (const auto& c : run.candidates) {
        EXPECT_NEAR(c.pose.position.cwiseAbs().maxCoeff(), 0.06, 1e-7);
    }
}

TEST(SurfaceSampler, TurnsAreEqualStepsAboutTheApproachAxis) {
    const SynthesisRun run = synthesize({{"turns", 4}}, 3, 8);
    ASSERT_EQ(run.candidates.size(), 8u);
    for (int point = 0; point < 2; ++point) {
        const auto& first = run.candidates[4 * point];
        for (int k = 1; k < 4; ++k) {
            const auto& next = run.candidates[4 * point + k];
            EXPECT_EQ(next.pose.position, first.pose.position);
            const double angle = std::acos(std::clamp((first.pose.orientation * Eigen::Vector3d::UnitX())
                                                          .dot(next.pose.orientation * Eigen::Vector3d::UnitX()),
                                                      -1.0, 1.0));
            EXPECT_NEAR(angle, (k == 2 ? 2 : 1) * M_PI / 2, 1e-6);
        }
    }
}

TEST(SurfaceSampler, TheSameSeedGivesTheSameCandidates) {
    const SynthesisRun a = synthesize({}, 42, 40);
    const SynthesisRun b = synthesize({}, 42, 40);
    const SynthesisRun c = synthesize({}, 43, 40);
    ASSERT_EQ(a.candidates.size(), b.candidates.size());
    for (std::size_t i = 0; i < a.candidates.size(); ++i)
        EXPECT_EQ(a.candidates[i].pose.position, b.candidates[i].pose.position);
    EXPECT_NE(a.candidates[0].pose.position, c.candidates[0].pose.position);
}

TEST(SurfaceSampler, ReportsProgressAndHonoursCancellation) {
    const SynthesisRun run = synthesize({}, 1, 1000);
    ASSERT_FALSE(run.progress.empty());
    EXPECT_EQ(run.progress.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(run.progress.begin(), run.progress.end()));
    const SynthesisRun cancelled = synthesize({}, 1, 1000, true);
    EXPECT_EQ(cancelled.status, GRASP_ERROR_CANCELLED);
    EXPECT_TRUE(cancelled.candidates.empty());
}

}  // namespace
