#include <grasp/geometry/pose.hpp>
#include <grasp/geometry/pose_average.hpp>
#include <grasp/geometry/pose_json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace grasp::geometry;

namespace {
constexpr double pi = std::numbers::pi;

TEST(Pose, YawOfNinetyDegreesIsAQuarterTurnAboutZ) {
    const Eigen::Quaterniond q = from_zyx({0.0, 0.0, pi / 2});
    EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-12);
    EXPECT_TRUE((q * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(Pose, ZyxAppliesYawThenPitchThenRollAboutTheNewAxes) {
    // yaw 90° then pitch 90° about the new y (= world -x): the body x axis ends up pointing down the world -z.
    const Eigen::Quaterniond q = from_zyx({0.0, pi / 2, pi / 2});
    EXPECT_TRUE((q * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
    EXPECT_TRUE((q * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
}

TEST(Pose, ZyxAnglesRoundTripAwayFromGimbalLock) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> angle(-pi, pi);
    std::uniform_real_distribution<double> pitch(-pi / 2 + 0.01, pi / 2 - 0.01);
    for (int i = 0; i < 1000; ++i) {
        const ZyxAngles in{angle(random), pitch(random), angle(random)};
        const ZyxAngles out = to_zyx(from_zyx(in));
        EXPECT_NEAR(out.roll, in.roll, 1e-9);
        EXPECT_NEAR(out.pitch, in.pitch, 1e-9);
        EXPECT_NEAR(out.yaw, in.yaw, 1e-9);
    }
}

TEST(Pose, GimbalLockStillGivesTheSameRotation) {
    const Eigen::Quaterniond q = from_zyx({0.3, pi / 2, 0.5});
    const Eigen::Quaterniond back = from_zyx(to_zyx(q));
    EXPECT_NEAR(std::abs(q.dot(back)), 1.0, 1e-9);
}

TEST(Pose, AngleDifferencesWrapIntoTheHalfOpenInterval) {
    EXPECT_DOUBLE_EQ(wrap_degrees(180.0), 180.0);
    EXPECT_DOUBLE_EQ(wrap_degrees(-180.0), 180.0);
    EXPECT_DOUBLE_EQ(wrap_degrees(190.0), -170.0);
    EXPECT_DOUBLE_EQ(wrap_degrees(-190.0), 170.0);
    EXPECT_DOUBLE_EQ(wrap_degrees(540.0), 180.0);
    EXPECT_DOUBLE_EQ(wrap_degrees(-720.5), -0.5);
    EXPECT_DOUBLE_EQ(wrap_degrees(0.0), 0.0);
}

TEST(Pose, CompositionAndInverse) {
    const Pose a{{1, 2, 3}, from_zyx({0.1, 0.2, 0.3})};
    const Pose b{{-0.5, 0.25, 4}, from_zyx({-0.7, 0.4, 2.0})};
    const Pose ab = a * b;
    EXPECT_TRUE(ab.isometry().isApprox(a.isometry() * b.isometry(), 1e-12));
    const Pose identity = a * a.inverse();
    EXPECT_LT(identity.position.norm(), 1e-12);
    EXPECT_NEAR(std::abs(identity.orientation.w()), 1.0, 1e-12);
}

TEST(Pose, AbiConversionKeepsXyzwOrder) {
    const Pose pose{{1, 2, 3}, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)};
    const grasp_pose c = to_abi(pose);
    EXPECT_EQ(c.orientation[0], 0.5);   // x
    EXPECT_EQ(c.orientation[1], -0.5);  // y
    EXPECT_EQ(c.orientation[3], 0.5);   // w
    const Pose back = from_abi(c);
    EXPECT_EQ(back.position, pose.position);
    EXPECT_EQ(back.orientation.coeffs(), pose.orientation.coeffs());
}
}  // namespace

namespace {

TEST(PoseAverage, TheMeanOfNoisySamplesIsTheTruePoseAndSignFlipsDoNotMatter) {
    std::mt19937 random(5);
    std::normal_distribution<double> noise(0.0, 0.0005);
    const Pose truth{{0.3, -0.2, 0.5}, from_zyx({0.4, -0.3, 2.9})};
    std::vector<Pose> samples;
    for (int i = 0; i < 400; ++i) {
        Pose s = truth;
        s.position += Eigen::Vector3d(noise(random), noise(random), noise(random));
        s.orientation =
            (truth.orientation * Eigen::Quaterniond(1.0, noise(random), noise(random), noise(random))).normalized();
        if (i % 2 == 1) s.orientation.coeffs() *= -1.0;  // the same rotation, the other sign
        samples.push_back(s);
    }
    const PoseAverage average = average_poses(samples);
    EXPECT_EQ(average.samples, 400u);
    EXPECT_LT((average.mean.position - truth.position).norm(), 1e-4);
    EXPECT_LT(average.mean.orientation.angularDistance(truth.orientation), 2e-4);
    EXPECT_LT(average.max_translation, 0.005);
    EXPECT_GT(average.max_translation, 0.0005);
}

TEST(PoseAverage, AMoveDuringTheWindowShowsAsTheLargestDeviation) {
    std::vector<Pose> samples(10);
    for (int i = 0; i < 10; ++i) {
        samples[i].position = Eigen::Vector3d(0.001 * i, 0, 0);  // 9 mm over the window
        samples[i].orientation = from_zyx({0, 0, degrees_to_radians(2.0 * i)});
    }
    const PoseAverage average = average_poses(samples);
    EXPECT_NEAR(average.mean.position.x(), 0.0045, 1e-12);
    EXPECT_NEAR(average.max_translation, 0.0045, 1e-12);
    EXPECT_NEAR(radians_to_degrees(average.max_rotation), 9.0, 0.05);
    EXPECT_NEAR(radians_to_degrees(to_zyx(average.mean.orientation).yaw), 9.0, 0.05);
}

TEST(PoseAverage, AnEmptyWindowIsRefused) { EXPECT_THROW(average_poses({}), std::invalid_argument); }

}  // namespace

TEST(PoseJson, RoundTripsAndFillsWhatIsMissing) {
    const Pose pose{{0.1, -0.2, 0.3}, Eigen::Quaterniond(0, 0, 0.6, 0.8)};
    const Pose back = pose_from_json(pose_to_json(pose), "p");
    EXPECT_TRUE(back.position.isApprox(pose.position));
    EXPECT_TRUE(back.orientation.isApprox(pose.orientation));
    const Pose origin = pose_from_json(nlohmann::json::object(), "p");
    EXPECT_EQ(origin.position, Eigen::Vector3d::Zero());
    EXPECT_EQ(origin.orientation.w(), 1.0);
    EXPECT_NEAR(pose_from_json({{"orientation", {0, 0, 2, 2}}}, "p").orientation.z(), std::sqrt(0.5), 1e-15);
}

// A naive norm of [1e200, 1e200, 0, 0] overflows and "normalises" to zeros: a robot would get no rotation.
TEST(PoseJson, HugeAndTinyQuaternionsNormaliseToTheirDirection) {
    for (const double scale : {1e200, 1e-200}) {
        const Pose pose = pose_from_json({0, 0, 0, scale, scale, 0, 0}, "object_pose");
        EXPECT_NEAR(pose.orientation.x(), std::sqrt(0.5), 1e-15) << scale;
        EXPECT_NEAR(pose.orientation.y(), std::sqrt(0.5), 1e-15) << scale;
    }
    EXPECT_THROW(pose_from_json({0, 0, 0, 0, 0, 0, 0}, "object_pose"), PoseError);
}

TEST(PoseJson, NamesTheKeyOfWhatIsWrong) {
    const auto message = [](const nlohmann::json& value) -> std::string {
        try {
            pose_from_json(value, "camera_to_world");
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "accepted";
    };
    EXPECT_EQ(message("up"),
              "camera_to_world: expected [x, y, z, qx, qy, qz, qw] or {position: [x, y, z], "
              "orientation: [x, y, z, w]}");
    EXPECT_EQ(message({{"position", {1, 2}}}), "camera_to_world.position: expected [x, y, z]");
    EXPECT_EQ(message({{"position", {1, "2", 3}}}), "camera_to_world.position: expected a number");
    EXPECT_EQ(message({{"orientation", {0, 0, 0, 0}}}), "camera_to_world.orientation: must be a non-zero quaternion");
    EXPECT_EQ(message({{"orientaton", {0, 0, 0, 1}}}),
              "camera_to_world.orientaton: unknown; a pose has a position and an orientation")
        << "a misspelt member must not silently mean the identity";
    EXPECT_EQ(message({{"position", {{"x", 1}, {"q", 2}}}}), "camera_to_world.position.q: not part of [x, y, z]");
    EXPECT_EQ(message({1, 2, 3, 0, 0, 0}),
              "camera_to_world: expected [x, y, z, qx, qy, qz, qw] or {position: "
              "[x, y, z], orientation: [x, y, z, w]}");
    EXPECT_EQ(message({1, 2, 3, 0, 0, 0, 0}), "camera_to_world: must be a non-zero quaternion");
}

TEST(PoseJson, ReadsTheRequestArrayAndTheDatasetsMapForms) {
    const Pose from_array = pose_from_json({0.5, 0, 0.02, 0, 0, 0, 2}, "object_pose");
    EXPECT_TRUE(from_array.position.isApprox(Eigen::Vector3d(0.5, 0, 0.02)));
    EXPECT_EQ(from_array.orientation.w(), 1.0) << "normalised";
    const Pose from_maps = pose_from_json(
        {{"position", {{"x", 0.1}, {"z", 0.3}}}, {"orientation", {{"x", 1}, {"y", 0}, {"z", 0}, {"w", 0}}}},
        "tcp_offset");
    EXPECT_TRUE(from_maps.position.isApprox(Eigen::Vector3d(0.1, 0, 0.3))) << "a missing coordinate is 0";
    EXPECT_EQ(from_maps.orientation.x(), 1.0);
}

TEST(PoseText, ReadsSevenNumbersWithSpacesOrCommas) {
    const Pose pose = grasp::geometry::pose_from_text("0.4, 0.1 0.4  1 0 0 0", "--tcp-pose");
    EXPECT_TRUE(pose.position.isApprox(Eigen::Vector3d(0.4, 0.1, 0.4)));
    EXPECT_EQ(pose.orientation.x(), 1.0);
    try {
        grasp::geometry::pose_from_text("1 2 3 0 0 0", "--object-pose");
        FAIL() << "six numbers accepted";
    } catch (const grasp::geometry::PoseError& e) {
        EXPECT_EQ(e.key(), "--object-pose");
        EXPECT_EQ(e.problem(), "expected \"x y z qx qy qz qw\", got \"1 2 3 0 0 0\"");
    }
    EXPECT_THROW(grasp::geometry::pose_from_text("1 2 3 0 0 0 1 9", "p"), grasp::geometry::PoseError);
    EXPECT_THROW(grasp::geometry::pose_from_text("1 2 3 0 0 0 0", "p"), grasp::geometry::PoseError);
    EXPECT_THROW(grasp::geometry::pose_from_text("1 2 nan 0 0 0 1", "p"), grasp::geometry::PoseError);
}
