#include <grasp/geometry/pose.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

using namespace grasp;
using geometry::degrees_to_radians;

namespace {

dataset::Candidate at(double x, double yaw_degrees = 0.0, double roll_degrees = 0.0, const std::string& frame = "") {
    return harness::make_candidate(
        {x, 0, 0}, geometry::from_zyx({degrees_to_radians(roll_degrees), 0.0, degrees_to_radians(yaw_degrees)}), frame);
}

std::vector<std::string> kept_ids(const nlohmann::json& config, std::vector<dataset::Candidate> input) {
    for (std::size_t i = 0; i < input.size(); ++i) input[i].id = dataset::candidate_id(i);
    const auto result = harness::process(*harness::make_instance(GRASP_PLUGIN_FILE, config), input);
    EXPECT_EQ(result.status, GRASP_OK) << result.message;
    std::vector<std::string> ids;
    for (const auto& c : result.candidates) ids.push_back(c.id);
    return ids;
}

// The O(N²) definition, written independently of the plugin: greedy, against every kept candidate.
std::vector<std::string> reference(const std::vector<dataset::Candidate>& input, double distance, double roll,
                                   double pitch, double yaw) {
    std::vector<std::size_t> kept;
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < input.size(); ++i) {
        bool duplicate = false;
        const geometry::ZyxAngles a = geometry::to_zyx(input[i].pose.orientation);
        for (std::size_t j : kept) {
            if (input[i].parent_frame_id != input[j].parent_frame_id) continue;
            const geometry::ZyxAngles b = geometry::to_zyx(input[j].pose.orientation);
            auto close = [](double x, double y, double limit) {
                return std::abs(geometry::wrap_degrees(geometry::radians_to_degrees(x) -
                                                       geometry::radians_to_degrees(y))) < limit;
            };
            if ((input[i].pose.position - input[j].pose.position).norm() < distance && close(a.roll, b.roll, roll) &&
                close(a.pitch, b.pitch, pitch) && close(a.yaw, b.yaw, yaw)) {
                duplicate = true;
                break;
            }
        }
        if (!duplicate) {
            kept.push_back(i);
            ids.push_back(dataset::candidate_id(i));
        }
    }
    return ids;
}

const nlohmann::json thesis{{"abs_euclidean_distance_threshold", 0.01},
                            {"abs_roll_distance_threshold", 20},
                            {"abs_pitch_distance_threshold", 20},
                            {"abs_yaw_distance_threshold", 20}};

TEST(DistanceFilter, DropsCandidatesCloseInPositionAndEveryAngle) {
    const auto ids = kept_ids(thesis, {at(0.0), at(0.005), at(0.005, 30), at(0.015), at(0.004, 0, 19.9)});
    EXPECT_EQ(ids, (std::vector<std::string>{"candidate_0", "candidate_2", "candidate_3"}));
}

TEST(DistanceFilter, ComparesOnlyWithCandidatesKeptBefore) {
    // 1 duplicates 0 and is dropped; 2 is within reach of 1 but not of 0, so it is kept.
    EXPECT_EQ(kept_ids(thesis, {at(0.0), at(0.006), at(0.012)}),
              (std::vector<std::string>{"candidate_0", "candidate_2"}));
}

TEST(DistanceFilter, AngleDifferencesWrapAroundPlusMinus180) {
    EXPECT_EQ(kept_ids(thesis, {at(0.0, 179.0), at(0.001, -179.0)}), std::vector<std::string>{"candidate_0"});
    EXPECT_EQ(kept_ids(thesis, {at(0.0, 170.0), at(0.001, -169.0)}).size(), 2u);
}

TEST(DistanceFilter, FramesAreSeparateAndAZeroDistanceKeepsAll) {
    EXPECT_EQ(kept_ids(thesis, {at(0.0), at(0.0, 0, 0, "tray")}).size(), 2u);
    nlohmann::json off = thesis;
    off["abs_euclidean_distance_threshold"] = 0;
    EXPECT_EQ(kept_ids(off, {at(0.0), at(0.0), at(0.0)}).size(), 3u);
}

TEST(DistanceFilter, EqualsTheQuadraticDefinitionOnRandomDataInBothGridLayouts) {
    std::mt19937 random(2024);
    for (int trial = 0; trial < 30; ++trial) {
        const double distance = std::uniform_real_distribution<double>(0.002, 0.05)(random);
        const double roll = std::uniform_real_distribution<double>(1, 90)(random);
        const double pitch = std::uniform_real_distribution<double>(1, 90)(random);
        const double yaw = std::uniform_real_distribution<double>(1, 90)(random);
        std::vector<dataset::Candidate> input;
        std::uniform_int_distribution<int> lattice(-6, 6);
        std::uniform_real_distribution<double> jitter(-1e-9, 1e-9);
        std::uniform_real_distribution<double> near_180(170, 190);
        std::uniform_real_distribution<double> any(-180, 180);
        for (int i = 0; i < 600; ++i) {
            // Positions on multiples of the threshold (cell borders) give pairs exactly at, or a hair from, the
            // threshold; yaws straddle ±180°.
            const Eigen::Vector3d p =
                distance * Eigen::Vector3d(lattice(random), lattice(random), lattice(random)) / 2.0 +
                Eigen::Vector3d(jitter(random), jitter(random), jitter(random));
            const double y = (i % 2 ? near_180(random) : any(random));
            auto c = harness::make_candidate(
                p,
                geometry::from_zyx(
                    {degrees_to_radians(any(random) / 8), degrees_to_radians(any(random) / 4), degrees_to_radians(y)}),
                i % 7 == 0 ? "tray" : "");
            input.push_back(c);
        }
        // One candidate a kilometre away makes the cells' box too large for the dense grid, so odd trials test the
        // hash grid.
        if (trial % 2)
            input.insert(input.begin() + 300,
                         harness::make_candidate({1000, 0, 0}, Eigen::Quaterniond::Identity(), ""));
        for (std::size_t i = 0; i < input.size(); ++i) input[i].id = dataset::candidate_id(i);
        const nlohmann::json config{{"abs_euclidean_distance_threshold", distance},
                                    {"abs_roll_distance_threshold", roll},
                                    {"abs_pitch_distance_threshold", pitch},
                                    {"abs_yaw_distance_threshold", yaw}};
        const auto fast = kept_ids(config, input);
        EXPECT_EQ(fast, reference(input, distance, roll, pitch, yaw)) << "trial " << trial;
        EXPECT_LT(fast.size(), input.size()) << "the data must have duplicates to be a test";
    }
}

TEST(DistanceFilter, RefusesNegativeThresholdsAndNonFinitePositions) {
    EXPECT_THROW(harness::make_instance(GRASP_PLUGIN_FILE, {{"abs_yaw_distance_threshold", -1}}), plugins::PluginError);
    const auto result = harness::process(*harness::make_instance(GRASP_PLUGIN_FILE, thesis),
                                         {at(std::numeric_limits<double>::infinity())});
    EXPECT_EQ(result.status, GRASP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(result.message.find("not finite"), std::string::npos) << result.message;
}

// Valid data with a threshold far below the positions' scale: cells the threshold wide would be numbered beyond
// 64 bits, which once failed with "too far out". The answer is still the definition's.
TEST(DistanceFilter, ATinyThresholdOrAFarPositionStillGivesTheDefinitionsAnswer) {
    std::vector<dataset::Candidate> input{at(0.5), at(0.5), at(0.5 + 1e-12), at(1e300), at(1e300), at(-3.0)};
    for (std::size_t i = 0; i < input.size(); ++i) input[i].id = dataset::candidate_id(i);
    for (const double distance : {1e-300, 1e-13, 1e-3}) {
        const nlohmann::json config{{"abs_euclidean_distance_threshold", distance},
                                    {"abs_roll_distance_threshold", 20},
                                    {"abs_pitch_distance_threshold", 20},
                                    {"abs_yaw_distance_threshold", 20}};
        const auto kept = kept_ids(config, input);
        EXPECT_EQ(kept, reference(input, distance, 20, 20, 20)) << "threshold " << distance;
        EXPECT_LT(kept.size(), input.size()) << "the exact repeats are duplicates at any positive threshold";
    }
}

}  // namespace
