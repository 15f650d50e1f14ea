#include "plugin_harness.hpp"

#include <grasp/sdk/scoring.hpp>

#include <gtest/gtest.h>

using namespace grasp;
using harness::make_candidate;

namespace {

// A closed box 0.2 x 0.1 x 0.4 whose corner is at the object origin: centre of mass and box centre (0.1, 0.05, 0.2).
struct Box {
    std::vector<float> vertices;
    std::vector<uint32_t> triangles;
    grasp_mesh_view view() const {
        return {vertices.data(), vertices.size() / 3, 3 * sizeof(float), triangles.data(), triangles.size() / 3, "",
                nullptr};
    }
};

Box box(float x, float y, float z) {
    Box b;
    for (int i = 0; i < 8; ++i) {
        b.vertices.insert(b.vertices.end(), {i & 1 ? x : 0.f, i & 2 ? y : 0.f, i & 4 ? z : 0.f});
    }
    // Twelve outward-facing triangles.
    b.triangles = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                   2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return b;
}

// Object at (1, 0, 0) turned 90° about z.
grasp_scoring_context context() {
    return harness::make_context({{1, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))},
                                 {});
}

TEST(CogDistance, WithoutAModelTheObjectOriginIsTheCentre) {
    const auto cog = harness::make_named_instance(GRASP_PLUGIN_FILE, "cog_distance", {{"weight", 2}});
    const auto result = harness::score(*cog, context(), {make_candidate({0.3, 0.4, 0})});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_NEAR(result.costs[0], 0.5 / 2, 1e-12);
}

TEST(CogDistance, WithAModelItsCentreOfMassIsTheCentre) {
    const Box b = box(0.2f, 0.1f, 0.4f);
    const grasp_mesh_view mesh = b.view();
    grasp_scoring_context c = context();
    c.object_model = &mesh;
    const auto cog = harness::make_named_instance(GRASP_PLUGIN_FILE, "cog_distance", {{"distance_threshold", 0.25}});
    const auto result = harness::score(*cog, c, {make_candidate({0.1, 0.05, 0.2}), make_candidate({0.1, 0.05, 0.5})});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_NEAR(result.costs[0], 0.0, 1e-7);
    EXPECT_NEAR(result.costs[1], 0.3, 1e-7);
    EXPECT_EQ(result.verdicts[1], sdk::MetricScorer::verdict_above_threshold);
}

TEST(CogDistance, CentreOfMassIsTheSolidsNotTheVertices) {
    // A box with one face split into extra triangles: the vertex mean moves, the centre of mass does not.
    Box b = box(0.2f, 0.2f, 0.2f);
    b.vertices.insert(b.vertices.end(), {0.2f, 0.1f, 0.1f});  // centre of the x = 0.2 face, vertex 8
    b.triangles.resize(b.triangles.size() - 6);
    b.triangles.insert(b.triangles.end(), {1, 3, 8, 3, 7, 8, 7, 5, 8, 5, 1, 8});
    const grasp_mesh_view mesh = b.view();
    grasp_scoring_context c = harness::make_context({}, {});
    c.object_model = &mesh;
    const auto result = harness::score(*harness::make_named_instance(GRASP_PLUGIN_FILE, "cog_distance"), c,
                                       {make_candidate({0.1, 0.1, 0.1})});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_NEAR(result.costs[0], 0.0, 1e-7);
}

TEST(CobbDistance, MeasuresToTheBoundingBoxCentreAndNeedsAModel) {
    const Box b = box(0.2f, 0.1f, 0.4f);
    const grasp_mesh_view mesh = b.view();
    grasp_scoring_context c = context();
    c.object_model = &mesh;
    const auto cobb = harness::make_named_instance(GRASP_PLUGIN_FILE, "cobb_distance");
    const auto result = harness::score(*cobb, c, {make_candidate({0.1, 0.05, 0.0})});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_NEAR(result.costs[0], 0.2, 1e-7);
    const auto without = harness::score(*cobb, context(), {make_candidate({0, 0, 0})});
    EXPECT_EQ(without.status, GRASP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(without.message.find("needs the object model"), std::string::npos);
}

}  // namespace
