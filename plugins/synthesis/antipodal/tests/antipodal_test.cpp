// The antipodal sampler on shapes with known answers (a cube, a bar the palm must not hit, boxes wider than the
// stroke), the gripper description's errors, and the plugin's candidates: the registry's parameter layout, the
// Snippet 4.2 widths, quality as an extra key, the quality floor, the seed and the count.
#include "antipodal_sampler.hpp"
#include "plugin_harness.hpp"

#include <grasp/plugins/candidate_views.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace grasp;

namespace {

// A box centred on the origin, triangles wound counter-clockwise seen from outside.
struct Box {
    std::vector<float> vertices;
    std::vector<uint32_t> triangles{0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                    2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    explicit Box(const Eigen::Vector3d& size) {
        for (int i = 0; i < 8; ++i) {
            vertices.insert(vertices.end(), {static_cast<float>((i & 1 ? 0.5 : -0.5) * size.x()),
                                             static_cast<float>((i & 2 ? 0.5 : -0.5) * size.y()),
                                             static_cast<float>((i & 4 ? 0.5 : -0.5) * size.z())});
        }
    }
    grasp_mesh_view view() const { return {vertices.data(), 8, 3 * sizeof(float), triangles.data(), 12, "", "box"}; }
};

antipodal::Sampler sampler_on(const Box& box, antipodal::ParallelJaw gripper = {}, antipodal::Settings settings = {}) {
    return antipodal::Sampler(box.vertices, box.triangles, std::move(gripper), settings);
}

}  // namespace

TEST(AntipodalSampler, OnACubeEveryGraspClosesAcrossOppositeFaces) {
    const Box cube({0.05, 0.05, 0.05});
    const auto sampler = sampler_on(cube);
    EXPECT_NEAR(sampler.centre_of_mass().norm(), 0.0, 1e-9);
    EXPECT_NEAR(sampler.torque_scale(), 0.025 * std::sqrt(3.0), 1e-7);
    std::mt19937_64 random(5);
    std::vector<antipodal::Grasp> grasps;
    antipodal::Evaluation evaluation;
    for (int i = 0; i < 200; ++i) sampler.sample(random, 0.0, grasps, evaluation);
    ASSERT_GT(grasps.size(), 100u);
    for (const auto& g : grasps) {
        EXPECT_NEAR(g.width, 0.05, 1e-6);
        const Eigen::Vector3d closing = g.orientation * Eigen::Vector3d::UnitX();
        EXPECT_NEAR(closing.cwiseAbs().maxCoeff(), 1.0, 1e-6) << "the closing axis is a face normal";
        const Eigen::Vector3d approach = g.orientation * Eigen::Vector3d::UnitZ();
        EXPECT_NEAR(approach.dot(closing), 0.0, 1e-9);
        EXPECT_NEAR(g.pre_grasp_width, 0.06, 1e-6) << "1.2 times the width";
        EXPECT_GT(g.epsilon, 0.0);
    }
}

// At a face's centre the contacts' arms lie on the grasp axis: only the soft fingers' torsion, γ·μ per unit
// normal force, resists torsion about it, so ε = γ·μ / L.
TEST(AntipodalSampler, AtAFacesCentreEpsilonIsTheAnalyticTorsionLimit) {
    const Box cube({0.05, 0.05, 0.05});
    antipodal::Settings settings;
    const auto sampler = sampler_on(cube, {}, settings);
    std::vector<antipodal::Grasp> grasps;
    antipodal::Evaluation evaluation;
    ASSERT_EQ(sampler.grasps_at({0.025, 0, 0}, {1, 0, 0}, 0.3, 0.0, grasps, evaluation), antipodal::Verdict::grasp);
    const double expected = settings.contact.torsion_m * settings.contact.friction / sampler.torque_scale();
    for (const auto& g : grasps) EXPECT_NEAR(g.epsilon, expected, 1e-9);
    antipodal::Settings hull = settings;
    hull.epsilon_from_hull = true;
    std::vector<antipodal::Grasp> reference;
    sampler_on(cube, {}, hull).grasps_at({0.025, 0, 0}, {1, 0, 0}, 0.3, 0.0, reference, evaluation);
    ASSERT_EQ(reference.size(), grasps.size());
    EXPECT_NEAR(reference.front().epsilon, grasps.front().epsilon, 1e-9);
}

TEST(AntipodalSampler, ObjectsWiderThanTheStrokeAreRefused) {
    const Box wide({0.1, 0.04, 0.04});  // shallow enough for the palm behind the pads
    std::vector<antipodal::Grasp> grasps;
    antipodal::Evaluation evaluation;
    EXPECT_EQ(sampler_on(wide).grasps_at({0.05, 0, 0}, {1, 0, 0}, 0.0, 0.0, grasps, evaluation),
              antipodal::Verdict::too_wide);
    antipodal::ParallelJaw wider;
    wider.stroke_max_m = 0.14;
    EXPECT_EQ(sampler_on(wide, wider).grasps_at({0.05, 0, 0}, {1, 0, 0}, 0.0, 0.0, grasps, evaluation),
              antipodal::Verdict::grasp);
    EXPECT_NEAR(grasps.front().pre_grasp_width, 0.12, 1e-9);
    antipodal::ParallelJaw fussy;
    fussy.min_width_threshold_m = 0.2;
    fussy.stroke_max_m = 0.3;
    EXPECT_EQ(sampler_on(wide, fussy).grasps_at({0.05, 0, 0}, {1, 0, 0}, 0.0, 0.0, grasps, evaluation),
              antipodal::Verdict::too_narrow);
}

// A 30 cm bar, 2 cm thick, grasped across its middle: approaching along the bar drives the palm (its face 4.1 cm
// behind the TCP, 6 cm deep along the bar's plane) into it; from about 40° off the bar's axis on, the bar passes
// beside the palm, and across it everything is clear.
TEST(AntipodalSampler, ThePalmAndFingersMustClearTheObjectAlongTheApproach) {
    const Box bar({0.02, 0.02, 0.3});
    antipodal::Settings settings;
    settings.approach_samples = 36;
    std::vector<antipodal::Grasp> grasps;
    antipodal::Evaluation evaluation;
    ASSERT_EQ(sampler_on(bar, {}, settings).grasps_at({0.01, 0, 0}, {1, 0, 0}, 0.0, 0.0, grasps, evaluation),
              antipodal::Verdict::grasp);
    EXPECT_EQ(evaluation.approaches, 36);
    EXPECT_LT(grasps.size(), 36u);
    for (const auto& g : grasps) {
        const Eigen::Vector3d approach = g.orientation * Eigen::Vector3d::UnitZ();
        EXPECT_LT(std::abs(approach.z()), 0.8) << "an approach along the bar was let through";
    }
    // Across the bar (approach along ±y) is clear.
    EXPECT_GE(grasps.size(), 2u);
}

// A 2 mm pin standing in a finger's path, narrower than the finger and off its centre line: the finger's sweep meets
// it. (Found by the evaluation: rays spaced across each finger let such features through, and the physics trials then
// collided on approach; docs/evaluation.md.)
TEST(AntipodalSampler, APinNarrowerThanAFingerInItsPathIsNotMissed) {
    const Box cube({0.03, 0.03, 0.03});
    antipodal::Settings settings;
    settings.approach_samples = 1;
    std::vector<antipodal::Grasp> clear;
    antipodal::Evaluation evaluation;
    ASSERT_EQ(sampler_on(cube, {}, settings).grasps_at({0.015, 0, 0}, {1, 0, 0}, 0.0, 0.0, clear, evaluation),
              antipodal::Verdict::grasp);
    ASSERT_EQ(clear.size(), 1u);
    // In the TCP frame: across the +x finger's thickness at its middle, 5.5 mm off its centre line (a quarter of its
    // 22 mm width), 30 mm back along the approach.
    const Eigen::Isometry3d tcp = Eigen::Translation3d(clear[0].position) * clear[0].orientation;
    const double finger_middle = 0.5 * clear[0].pre_grasp_width + 0.5 * antipodal::ParallelJaw{}.finger_thickness_m;
    const Eigen::Vector3d pin = tcp * Eigen::Vector3d(finger_middle, 0.0055, -0.03);
    Box with_pin = cube;
    const Box small({0.002, 0.002, 0.002});
    for (std::size_t i = 0; i < small.vertices.size(); ++i) {
        with_pin.vertices.push_back(small.vertices[i] + static_cast<float>(pin[static_cast<Eigen::Index>(i % 3)]));
    }
    for (const uint32_t index : small.triangles) with_pin.triangles.push_back(index + 8);
    std::vector<antipodal::Grasp> grasps;
    EXPECT_EQ(sampler_on(with_pin, {}, settings).grasps_at({0.015, 0, 0}, {1, 0, 0}, 0.0, 0.0, grasps, evaluation),
              antipodal::Verdict::collides);
    EXPECT_TRUE(grasps.empty());
}

TEST(AntipodalSampler, AGripperDescriptionNamesTheKeyItRefuses) {
    auto error_of = [](const nlohmann::json& json) {
        try {
            antipodal::parallel_jaw_from_json(json);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error_of({{"finger", {{"length_m", -1}}}}), "finger/length_m: expected a positive number");
    EXPECT_EQ(error_of({{"stroke_m", {0.1, 0.05}}}), "stroke_m: expected [min, max] openings with 0 <= min < max");
    EXPECT_EQ(error_of({{"strokes", 1}}), "strokes: not a parallel-jaw gripper key");
    EXPECT_EQ(error_of({{"gripper_type", 3}}),
              "gripper_type: expected 1 (parallel_two_finger) or 2 (pneumatic_two_finger)");
    EXPECT_EQ(error_of({{"pad", {{"length_m", 0.1}}}}), "pad/length_m: longer than finger/length_m");
    EXPECT_EQ(error_of(nlohmann::json::object()), "");
}

namespace {

harness::SynthesisRun synthesize(const Box& box, const nlohmann::json& gripper, uint64_t seed, uint64_t count,
                                 double min_quality, const nlohmann::json& config = nlohmann::json::object()) {
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, config);
    return harness::synthesize(*instance, box.view(), gripper, seed, count, min_quality);
}

}  // namespace

TEST(AntipodalPlugin, CandidatesCarryTheRegistrysParametersAndTheirQuality) {
    const Box box({0.04, 0.03, 0.05});
    const harness::SynthesisRun run =
        synthesize(box, {{"force_n", 80.0}, {"velocity_mps", 0.05}, {"grasping_model", 2}}, 3, 40, 0.0);
    ASSERT_EQ(run.status, GRASP_OK) << run.message;
    ASSERT_EQ(run.candidates.size(), 40u);
    for (const auto& c : run.candidates) {
        EXPECT_EQ(c.method_type, 3);
        EXPECT_EQ(c.gripper_type, 1);
        ASSERT_EQ(c.gripper_parameters.size(), 6u);
        EXPECT_EQ(c.gripper_parameters[0], 80.0);
        EXPECT_EQ(c.gripper_parameters[1], 0.05);
        const double width = c.gripper_parameters[3];
        EXPECT_TRUE(std::abs(width - 0.04) < 1e-6 || std::abs(width - 0.03) < 1e-6 || std::abs(width - 0.05) < 1e-6);
        EXPECT_NEAR(c.gripper_parameters[2], 1.2 * width, 1e-9);
        EXPECT_NEAR(c.gripper_parameters[4], 1.2 * width, 1e-9);
        EXPECT_EQ(c.gripper_parameters[5], 2.0);
        EXPECT_GT(harness::extra_number(c, "quality"), 0.0);
        EXPECT_NEAR(harness::extra_number(c, "width"), width, 1e-9);
    }
    const harness::SynthesisRun pneumatic =
        synthesize(box, {{"gripper_type", 2}, {"stroke_m", {0.02, 0.06}}}, 3, 10, 0.0);
    ASSERT_EQ(pneumatic.status, GRASP_OK) << pneumatic.message;
    ASSERT_EQ(pneumatic.candidates.size(), 10u) << "an empty answer would pass the loop below";
    for (const auto& c : pneumatic.candidates) {
        EXPECT_EQ(c.gripper_type, 2);
        EXPECT_EQ(c.gripper_parameters.size(), 3u);
        EXPECT_LE(c.gripper_parameters[0], 0.06);
    }
}

TEST(AntipodalPlugin, TheQualityFloorTheSeedAndTheCountAreHonoured) {
    const Box box({0.04, 0.03, 0.05});
    const harness::SynthesisRun all = synthesize(box, {}, 9, 60, 0.0);
    ASSERT_EQ(all.status, GRASP_OK) << all.message;
    ASSERT_EQ(all.candidates.size(), 60u) << "the median and the comparisons below need candidates";
    std::vector<double> qualities;
    for (const auto& c : all.candidates) qualities.push_back(harness::extra_number(c, "quality"));
    std::sort(qualities.begin(), qualities.end());
    const double median = qualities[qualities.size() / 2];
    const harness::SynthesisRun good = synthesize(box, {}, 9, 20, median);
    ASSERT_EQ(good.status, GRASP_OK);
    EXPECT_EQ(good.candidates.size(), 20u);
    for (const auto& c : good.candidates) EXPECT_GE(harness::extra_number(c, "quality"), median);
    const harness::SynthesisRun again = synthesize(box, {}, 9, 60, 0.0);
    ASSERT_EQ(again.candidates.size(), all.candidates.size());
    for (std::size_t i = 0; i < all.candidates.size(); ++i) {
        EXPECT_EQ(again.candidates[i].pose.position, all.candidates[i].pose.position);
    }
    EXPECT_NE(synthesize(box, {}, 10, 60, 0.0).candidates.front().pose.position, all.candidates.front().pose.position);
}

TEST(AntipodalPlugin, AFingerJointGivesTheDofFromTheWidth) {
    const Box box({0.04, 0.04, 0.04});
    const harness::SynthesisRun run =
        synthesize(box, {{"stroke_m", {0.0, 0.08}}, {"finger_joint", {{"open", 0.0}, {"closed", 0.8}}}}, 1, 5, 0.0);
    ASSERT_EQ(run.status, GRASP_OK) << run.message;
    ASSERT_EQ(run.candidates.size(), 5u) << "an empty answer would pass the loop below";
    for (const auto& c : run.candidates) {
        ASSERT_EQ(c.dofs.size(), 1u);
        EXPECT_NEAR(c.dofs[0], 0.4, 1e-6) << "half the stroke closed";
    }
}

TEST(AntipodalPlugin, ABadGripperIsRefusedWithTheKey) {
    const Box box({0.04, 0.04, 0.04});
    const harness::SynthesisRun run = synthesize(box, {{"finger", {{"width_m", "wide"}}}}, 1, 5, 0.0);
    EXPECT_EQ(run.status, GRASP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(run.message, "gripper: finger/width_m: expected a positive number");
}

TEST(AntipodalPlugin, AnObjectTheGripperCannotHoldGivesNoCandidateAndNoHang) {
    const Box huge({0.5, 0.5, 0.5});
    const harness::SynthesisRun run = synthesize(huge, {}, 1, 10, 0.0, {{"max_samples_per_candidate", 50}});
    EXPECT_EQ(run.status, GRASP_OK);
    EXPECT_TRUE(run.candidates.empty());
}
