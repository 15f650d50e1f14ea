// The suction sampler on shapes with known answers: a flat face (a perfect seal, the vacuum's force and the load
// margin by hand), a face's edge and a narrow cylinder (no seal), a wide cylinder (the lip's sag r²/2R), a wall
// beside the cup (the body collides), a heavy part; and the plugin's candidates.
#include "plugin_harness.hpp"
#include "suction_sampler.hpp"

#include <grasp/plugins/candidate_views.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace grasp;

namespace {

struct Mesh {
    std::vector<float> vertices;
    std::vector<uint32_t> triangles;
    void add_box(const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
        const auto first = static_cast<uint32_t>(vertices.size() / 3);
        for (int i = 0; i < 8; ++i) {
            vertices.insert(vertices.end(), {static_cast<float>(i & 1 ? high.x() : low.x()),
                                             static_cast<float>(i & 2 ? high.y() : low.y()),
                                             static_cast<float>(i & 4 ? high.z() : low.z())});
        }
        for (const uint32_t i : {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5}) {
            triangles.push_back(first + i);
        }
    }
    // A closed cylinder about z, `segments` facets round.
    void add_cylinder(double radius, double length, int segments) {
        const auto first = static_cast<uint32_t>(vertices.size() / 3);
        for (int i = 0; i < segments; ++i) {
            const double a = 2.0 * std::numbers::pi * i / segments;
            for (const double z : {-0.5 * length, 0.5 * length}) {
                vertices.insert(vertices.end(), {static_cast<float>(radius * std::cos(a)),
                                                 static_cast<float>(radius * std::sin(a)), static_cast<float>(z)});
            }
        }
        vertices.insert(vertices.end(),
                        {0.f, 0.f, static_cast<float>(-0.5 * length), 0.f, 0.f, static_cast<float>(0.5 * length)});
        const uint32_t bottom = first + 2 * segments, top = bottom + 1;
        for (int i = 0; i < segments; ++i) {
            const uint32_t a0 = first + 2 * i, a1 = a0 + 1, b0 = first + 2 * ((i + 1) % segments), b1 = b0 + 1;
            triangles.insert(triangles.end(), {a0, b0, b1, a0, b1, a1, bottom, b0, a0, top, a1, b1});
        }
    }
    grasp_mesh_view view() const {
        return {vertices.data(), vertices.size() / 3, 3 * sizeof(float), triangles.data(), triangles.size() / 3, "",
                "test"};
    }
};

Mesh box(const Eigen::Vector3d& size) {
    Mesh m;
    m.add_box(-0.5 * size, 0.5 * size);
    return m;
}

suction::Sampler sampler_on(const Mesh& mesh, suction::Settings settings = {}, suction::Cup cup = {}) {
    return suction::Sampler(mesh.vertices, mesh.triangles, cup, settings);
}

}  // namespace

// A 20 mm cup at 60 kPa pulls 60e3 · π · 0.01² = 18.85 N. On a flat top face with gravity straight down, the
// 0.2 kg part only pulls off (1.96 N, its centre of mass on the cup's axis): the share is 0.104, twice that with
// the safety factor, so the margin is 0.792, and the seal is perfect.
TEST(SuctionSampler, OnAFlatFaceTheSealIsPerfectAndTheMarginIsTheWeightsShareOfThePull) {
    const Mesh part = box({0.1, 0.1, 0.05});
    suction::Settings settings;
    settings.gravity = Eigen::Vector3d(0, 0, -1);
    const auto sampler = sampler_on(part, settings);
    EXPECT_NEAR(sampler.holding_force(), 60e3 * std::numbers::pi * 1e-4, 1e-9);
    std::vector<suction::Grasp> grasps;
    ASSERT_EQ(sampler.grasps_at({0, 0, 0.025}, {0, 0, 1}, 0.0, 0.0, grasps), suction::Verdict::grasp);
    ASSERT_EQ(grasps.size(), 1u);
    EXPECT_NEAR(grasps[0].seal, 1.0, 1e-6);
    const double share = 0.2 * 9.80665 / sampler.holding_force();
    EXPECT_NEAR(grasps[0].load_margin, 1.0 - 2.0 * share, 1e-9);
    EXPECT_NEAR((grasps[0].orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1e-9) << "approach into the face";
    // With gravity from anywhere the part may also hang sideways off the cup: the margin can only shrink.
    std::vector<suction::Grasp> anywhere;
    sampler_on(part).grasps_at({0, 0, 0.025}, {0, 0, 1}, 0.0, 0.0, anywhere);
    ASSERT_EQ(anywhere.size(), 1u);
    EXPECT_LT(anywhere[0].load_margin, grasps[0].load_margin);
}

TEST(SuctionSampler, ALipOverAnEdgeOrRoundANarrowRodDoesNotSeal) {
    std::vector<suction::Grasp> grasps;
    EXPECT_EQ(sampler_on(box({0.1, 0.1, 0.05})).grasps_at({0.045, 0, 0.025}, {0, 0, 1}, 0.0, 0.0, grasps),
              suction::Verdict::no_seal);
    Mesh rod;
    rod.add_cylinder(0.012, 0.1, 256);
    EXPECT_EQ(sampler_on(rod).grasps_at({0.012, 0, 0}, {1, 0, 0}, 0.0, 0.0, grasps), suction::Verdict::no_seal);
    EXPECT_TRUE(grasps.empty());
}

// On a cylinder of radius R the lip's ends sag R - sqrt(R² - r²) below its centre: 0.5 mm for R = 10 cm, r = 1 cm,
// a sixth of the 3 mm compliance used.
TEST(SuctionSampler, OnAWideCylinderTheSealLosesTheLipsSag) {
    Mesh drum;
    drum.add_cylinder(0.1, 0.1, 1024);
    suction::Settings settings;
    settings.object_mass_kg = 0.01;
    std::vector<suction::Grasp> grasps;
    ASSERT_EQ(sampler_on(drum, settings).grasps_at({0.1, 0, 0}, {1, 0, 0}, 0.0, 0.0, grasps), suction::Verdict::grasp);
    const double sag = 0.1 - std::sqrt(0.1 * 0.1 - 0.01 * 0.01);
    EXPECT_NEAR(grasps[0].seal, 1.0 - sag / 0.003, 0.01);
}

TEST(SuctionSampler, TheCupsBodyMustClearAWallBesideIt) {
    Mesh part;
    part.add_box({-0.05, -0.05, -0.02}, {0.05, 0.05, 0});
    part.add_box({0.02, -0.05, 0}, {0.03, 0.05, 0.05});  // a wall standing on the plate
    std::vector<suction::Grasp> grasps;
    const auto sampler = sampler_on(part);
    EXPECT_EQ(sampler.grasps_at({-0.01, 0, 0}, {0, 0, 1}, 0.0, 0.0, grasps), suction::Verdict::grasp)
        << "the 15 mm body ends 5 mm short of the wall";
    EXPECT_EQ(sampler.grasps_at({0.008, 0, 0}, {0, 0, 1}, 0.0, 0.0, grasps), suction::Verdict::collides)
        << "the lip clears the wall, the body does not";
}

TEST(SuctionSampler, APartTooHeavyForTheVacuumIsRefused) {
    suction::Settings settings;
    settings.object_mass_kg = 1.0;  // 9.8 N against 18.85 N, with a safety factor of 2
    std::vector<suction::Grasp> grasps;
    EXPECT_EQ(sampler_on(box({0.1, 0.1, 0.05}), settings).grasps_at({0, 0, 0.025}, {0, 0, 1}, 0.0, 0.0, grasps),
              suction::Verdict::too_heavy);
}

TEST(SuctionSampler, ACupDescriptionNamesTheKeyItRefuses) {
    auto error_of = [](const nlohmann::json& json) {
        try {
            grasp::sdk::suction_cup_from_json(json);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error_of({{"lip", {{"diameter_m", 0}}}}), "lip/diameter_m: expected a positive number");
    EXPECT_EQ(error_of({{"vacuum_kpa", 150}}), "vacuum_kpa: more than the atmosphere (101.3 kPa)");
    EXPECT_EQ(error_of({{"radius", 1}}), "radius: not a suction cup key");
    EXPECT_EQ(error_of({{"lip", {{"length_m", 0.02}, {"width_m", 0.07}}}}), "lip/width_m: wider than lip/length_m");
    EXPECT_EQ(error_of(nlohmann::json::object()), "");
}

namespace {

harness::SynthesisRun synthesize(const Mesh& mesh, const nlohmann::json& cup, uint64_t seed, uint64_t count,
                                 const nlohmann::json& config = nlohmann::json::object()) {
    const auto instance = harness::make_instance(GRASP_PLUGIN_FILE, config);
    return harness::synthesize(*instance, mesh.view(), cup, seed, count);
}

}  // namespace

TEST(SuctionPlugin, CandidatesCarryTheCupAndTheirQualityAndRepeatForASeed) {
    const Mesh part = box({0.1, 0.08, 0.05});
    const nlohmann::json oval{{"lip", {{"length_m", 0.076}, {"width_m", 0.022}}}, {"compliance_m", 0.005}};
    const harness::SynthesisRun run = synthesize(part, oval, 4, 30, {{"turns", 4}});
    ASSERT_EQ(run.status, GRASP_OK) << run.message;
    ASSERT_EQ(run.candidates.size(), 30u);
    for (const auto& c : run.candidates) {
        EXPECT_EQ(c.method_type, 4);
        EXPECT_EQ(c.gripper_type, 3);
        ASSERT_EQ(c.gripper_parameters.size(), 2u);
        EXPECT_NEAR(c.gripper_parameters[0], 0.5 * std::sqrt(0.076 * 0.022), 1e-12);
        // The oval lies on one face: the point is at least half the lip's width inside every edge of that face.
        const Eigen::Vector3d long_axis = c.pose.orientation * Eigen::Vector3d::UnitX();
        for (int k = 0; k < 3; ++k) {
            const double half = 0.5 * Eigen::Vector3d(0.1, 0.08, 0.05)[k];
            if (std::abs(std::abs(c.pose.position[k]) - half) < 1e-6) continue;  // the axis of the face's normal
            EXPECT_LE(std::abs(c.pose.position[k]) + 0.5 * 0.076 * std::abs(long_axis[k]), half + 1e-3);
        }
    }
    const harness::SynthesisRun again = synthesize(part, oval, 4, 30, {{"turns", 4}});
    ASSERT_EQ(again.candidates.size(), run.candidates.size());
    for (std::size_t i = 0; i < run.candidates.size(); ++i) {
        EXPECT_EQ(again.candidates[i].pose.position, run.candidates[i].pose.position);
    }
    const harness::SynthesisRun refused = synthesize(part, {{"lip", "round"}}, 4, 30);
    EXPECT_EQ(refused.status, GRASP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(refused.message, "gripper: lip: expected {length_m, width_m} or {diameter_m}");
}

// The plugin's own settings, each refused naming its key (harness::make_instance creates it directly, as the
// conformance suite does, so the plugin's checks are reached whatever the schema says).
TEST(SuctionPlugin, BadSettingsAreRefusedNamingTheKey) {
    const auto refusal = [](const nlohmann::json& config) {
        return harness::creation_refusal(GRASP_PLUGIN_FILE, config);
    };
    const std::vector<std::pair<nlohmann::json, std::string>> cases{
        {{{"gravity", {0, 0, 0}}}, "gravity: expected a non-zero [x, y, z]"},
        {{{"gravity", {0, 9.81}}}, "gravity: expected a non-zero [x, y, z]"},
        {{{"object_mass_kg", 0}}, "object_mass_kg: must be above 0"},
        {{{"safety_factor", 0.5}}, "safety_factor: must be at least 1"},
        {{{"lip_points", 5}}, "lip_points: must be at least 6"},
        {{{"turns", 0}}, "turns: must be at least 1"},
    };
    for (const auto& [config, expected] : cases) {
        EXPECT_NE(refusal(config).find(expected), std::string::npos) << config.dump() << ": " << refusal(config);
    }
    EXPECT_EQ(refusal({{"object_mass_kg", 1.5}, {"turns", 2}}), "accepted");
}
