// Grasp quality on cases with known answers: opposite faces of a cube (closure with soft fingers, rank-deficient
// with hard ones), three contacts round a sphere, contacts on adjacent faces (no closure), the antipodal test at
// the friction cone's edge, ε's dependence on μ and its scale invariance, and the robust quality's seeding.
#include <grasp/quality/grasp_quality.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace grasp::quality;

namespace {

const double half = 0.025;  // a 5 cm cube

std::vector<Contact> opposite_faces(double scale = 1.0) {
    return {{{scale * half, 0, 0}, {1, 0, 0}}, {{-scale * half, 0, 0}, {-1, 0, 0}}};
}

Frame cube_frame(double scale = 1.0) { return {Eigen::Vector3d::Zero(), scale * half}; }

// The hull's support in direction u: no direction may have less than ε, or the ε-ball would stick out.
double support(const std::vector<Wrench>& wrenches, const Wrench& u) {
    double best = -1e300;
    for (const Wrench& w : wrenches) best = std::max(best, u.dot(w));
    return best;
}

}  // namespace

TEST(GraspQuality, OppositeFacesOfACubeWithSoftFingersAreInForceClosure) {
    const auto wrenches = primitive_wrenches(opposite_faces(), ContactModel{}, cube_frame());
    EXPECT_EQ(wrenches.size(), 2u * 8u * 2u);
    const Quality q = evaluate(wrenches);
    EXPECT_TRUE(q.force_closure) << q.why;
    // The weakest direction is torsion about the grasp axis: the contacts' arms lie along it, so only the soft
    // fingers' torsion, γ·μ / L, resists it.
    const ContactModel model;
    EXPECT_NEAR(q.epsilon, model.torsion_m * model.friction / half, 1e-9);
    EXPECT_GT(q.volume, 0.0);
    // ε is the inscribed ball's radius: every direction's support reaches it, and random directions come near it.
    std::mt19937 random(3);
    std::normal_distribution<double> gauss;
    double smallest = 1e300;
    for (int i = 0; i < 20000; ++i) {
        Wrench u;
        for (int k = 0; k < 6; ++k) u[k] = gauss(random);
        u.normalize();
        const double h = support(wrenches, u);
        EXPECT_GE(h, q.epsilon - 1e-9);
        smallest = std::min(smallest, h);
    }
    EXPECT_LT(smallest, 3.0 * q.epsilon) << "sampled directions never came near the hull's nearest facet";
    std::printf(
        "cube, opposite faces, soft fingers, mu 0.5: epsilon %.4f, smallest sampled support %.4f, volume %.3g\n",
        q.epsilon, smallest, q.volume);
}

TEST(GraspQuality, TwoHardContactsAreRankDeficient) {
    ContactModel hard;
    hard.soft_finger = false;
    const Quality q = evaluate(primitive_wrenches(opposite_faces(), hard, cube_frame()));
    EXPECT_FALSE(q.force_closure);
    EXPECT_EQ(q.epsilon, 0.0);
    EXPECT_NE(q.why.find("fewer than 6 dimensions"), std::string::npos) << q.why;
}

TEST(GraspQuality, ThreeHardContactsRoundASphereAreInForceClosure) {
    std::vector<Contact> contacts;
    for (int i = 0; i < 3; ++i) {
        const double a = 2.0 * M_PI * i / 3.0;
        const Eigen::Vector3d n(std::cos(a), std::sin(a), 0.0);
        contacts.push_back({0.04 * n, n});
    }
    ContactModel hard;
    hard.soft_finger = false;
    const Quality q = evaluate(primitive_wrenches(contacts, hard, {Eigen::Vector3d::Zero(), 0.04}));
    EXPECT_TRUE(q.force_closure) << q.why;
    EXPECT_GT(q.epsilon, 0.0);
}

TEST(GraspQuality, ContactsOnAdjacentFacesAreNotInForceClosure) {
    const std::vector<Contact> contacts{{{half, 0, 0}, {1, 0, 0}}, {{0, half, 0}, {0, 1, 0}}};
    const Quality q = evaluate(primitive_wrenches(contacts, ContactModel{}, cube_frame()));
    EXPECT_FALSE(q.force_closure);
    EXPECT_EQ(q.epsilon, 0.0);
    EXPECT_FALSE(antipodal(contacts[0], contacts[1], 0.5));
}

TEST(GraspQuality, TheAntipodalTestStopsAtTheFrictionConesEdge) {
    // The line from one face to a point 4 cm up the other is 38.7° off the normals: outside μ = 0.5's 26.6° cone,
    // inside μ = 1's 45°.
    const Contact a{{half, 0, 0}, {1, 0, 0}};
    const Contact b{{-half, 0.04, 0}, {-1, 0, 0}};
    EXPECT_FALSE(antipodal(a, b, 0.5));
    EXPECT_TRUE(antipodal(a, b, 1.0));
    EXPECT_TRUE(antipodal(opposite_faces()[0], opposite_faces()[1], 0.1));
    EXPECT_FALSE(antipodal(a, a, 0.5));
}

TEST(GraspQuality, EpsilonGrowsWithFrictionAndIgnoresScale) {
    double previous = 0.0;
    for (const double mu : {0.3, 0.5, 0.8}) {
        ContactModel model;
        model.friction = mu;
        const double epsilon = evaluate(primitive_wrenches(opposite_faces(), model, cube_frame())).epsilon;
        EXPECT_GT(epsilon, previous) << "mu " << mu;
        previous = epsilon;
    }
    ContactModel scaled;
    scaled.torsion_m *= 2.0;
    const double small = evaluate(primitive_wrenches(opposite_faces(), ContactModel{}, cube_frame())).epsilon;
    const double large = evaluate(primitive_wrenches(opposite_faces(2.0), scaled, cube_frame(2.0))).epsilon;
    EXPECT_NEAR(large, small, 1e-9 * small);
}

TEST(GraspQuality, RobustQualityIsSeededAndFallsAtTheConesEdge) {
    const Noise noise;
    const double centred = probability_of_force_closure(opposite_faces(), ContactModel{}, cube_frame(), noise);
    EXPECT_DOUBLE_EQ(centred, 1.0);
    // The contact line 25° off the normals, just inside μ = 0.5's 26.6°: noise tips it out some of the time.
    const std::vector<Contact> marginal{{{half, 0, 0}, {1, 0, 0}},
                                        {{-half, 2 * half * std::tan(25.0 * M_PI / 180.0), 0}, {-1, 0, 0}}};
    Noise wide = noise;
    wide.normal_rad = 0.1;
    const double edge = probability_of_force_closure(marginal, ContactModel{}, cube_frame(), wide);
    EXPECT_GT(edge, 0.0);
    EXPECT_LT(edge, 1.0);
    EXPECT_EQ(edge, probability_of_force_closure(marginal, ContactModel{}, cube_frame(), wide));
}

TEST(TwoContactEpsilon, EqualsTheHullsOnTheCube) {
    const auto contacts = opposite_faces();
    const ContactModel model;
    EXPECT_NEAR(two_contact_epsilon(contacts[0], contacts[1], model, cube_frame()),
                model.torsion_m * model.friction / half, 1e-9);
    ContactModel hard = model;
    hard.soft_finger = false;
    EXPECT_EQ(two_contact_epsilon(contacts[0], contacts[1], hard, cube_frame()), 0.0);
}

// Contacts anywhere, normals anywhere: closure or not, ε as qhull finds it. The cases include exactly antipodal
// pairs (degenerate: many wrenches on one facet) and pairs off the centre of mass.
TEST(TwoContactEpsilon, EqualsTheHullsOnRandomContactPairs) {
    std::mt19937 random(11);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto vector = [&] {
        Eigen::Vector3d v;
        for (int k = 0; k < 3; ++k) v[k] = gauss(random);
        return v;
    };
    int closed = 0;
    const int cases = 300;
    for (int i = 0; i < cases; ++i) {
        ContactModel model;
        model.friction = 0.2 + 0.8 * unit(random);
        model.cone_edges = 4 + static_cast<int>(8 * unit(random));
        model.torsion_m = 0.001 + 0.01 * unit(random);
        const Eigen::Vector3d axis = vector().normalized();
        const double width = 0.01 + 0.08 * unit(random);
        Contact a{0.01 * vector() + 0.5 * width * axis, axis};
        Contact b{a.position - width * axis, -axis};
        if (i % 3 != 0) {  // not exactly antipodal
            a.normal = (a.normal + 0.4 * unit(random) * vector()).normalized();
            b.normal = (b.normal + 0.4 * unit(random) * vector()).normalized();
        }
        const Frame frame{0.005 * vector(), 0.05};
        const Quality reference = evaluate(primitive_wrenches({a, b}, model, frame));
        const double epsilon = two_contact_epsilon(a, b, model, frame);
        ASSERT_EQ(epsilon > 0.0, reference.force_closure) << "case " << i << ": " << reference.why;
        ASSERT_NEAR(epsilon, reference.epsilon, 1e-9 * std::max(1.0, reference.epsilon)) << "case " << i;
        closed += reference.force_closure ? 1 : 0;
    }
    // Both outcomes were exercised.
    EXPECT_GT(closed, cases / 5);
    EXPECT_LT(closed, cases);
}
