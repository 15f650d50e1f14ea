#include "ik_solver.hpp"
#include "plugin_harness.hpp"

#include <grasp/sdk/scoring.hpp>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include <fstream>
#include <random>

using namespace grasp;
using joints::IkOptions;
using joints::IkSolver;
using joints::KinematicChain;

namespace {

std::filesystem::path robot(const std::string& file) { return harness::source_dir() / "configs/robots" / file; }

struct Robot {
    const char* file;
    const char* start;
    const char* end;
};
const Robot robots[] = {{"ur5_robot.urdf", "base_link", "ee_link"},
                        {"ur10_robot.urdf", "base_link", "ee_link"},
                        {"panda_arm.urdf", "panda_link0", "panda_link8"}};

Eigen::VectorXd random_within_limits(const KinematicChain& chain, std::mt19937_64& random) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(chain.dof()));
    for (std::size_t i = 0; i < chain.dof(); ++i) {
        const auto& limit = chain.limits()[i];
        const double low = limit.bounded ? std::max(limit.lower, -M_PI) : -M_PI;
        const double high = limit.bounded ? std::min(limit.upper, M_PI) : M_PI;
        q(static_cast<Eigen::Index>(i)) = std::uniform_real_distribution<double>(low, high)(random);
    }
    return q;
}

KDL::JntArray to_kdl(const Eigen::VectorXd& q) {
    KDL::JntArray joints(static_cast<unsigned>(q.size()));
    for (Eigen::Index i = 0; i < q.size(); ++i) joints(static_cast<unsigned>(i)) = q(i);
    return joints;
}

Eigen::Isometry3d kdl_forward(const KinematicChain& chain, const Eigen::VectorXd& q) {
    KDL::ChainFkSolverPos_recursive fk(chain.kdl());
    KDL::Frame frame;
    fk.JntToCart(to_kdl(q), frame);
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) out.linear()(r, c) = frame.M(r, c);
        out.translation()(r) = frame.p(r);
    }
    return out;
}

TEST(Kinematics, ForwardKinematicsAndJacobianAgreeWithKdl) {
    std::mt19937_64 random(1);
    for (const Robot& r : robots) {
        const KinematicChain chain = KinematicChain::from_urdf(robot(r.file), r.start, r.end);
        for (int trial = 0; trial < 200; ++trial) {
            const Eigen::VectorXd q = random_within_limits(chain, random);
            KinematicChain::Jacobian jacobian;
            const Eigen::Isometry3d pose = chain.forward(q, jacobian);
            EXPECT_TRUE(pose.isApprox(kdl_forward(chain, q), 1e-12)) << r.file;
            EXPECT_TRUE(pose.isApprox(chain.forward(q), 1e-14)) << r.file;
            // The Jacobian against finite differences of the pose.
            for (Eigen::Index j = 0; j < q.size(); ++j) {
                Eigen::VectorXd step = q;
                step(j) += 1e-7;
                const Eigen::Matrix<double, 6, 1> change = joints::pose_error(pose, chain.forward(step)) / 1e-7;
                EXPECT_LT((change - jacobian.col(j)).norm(), 1e-5) << r.file << " joint " << j;
            }
        }
    }
}

TEST(Kinematics, LimitsComeFromTheUrdfAndBadChainsAreNamed) {
    const KinematicChain panda = KinematicChain::from_urdf(robot("panda_arm.urdf"), "panda_link0", "panda_link8");
    ASSERT_EQ(panda.dof(), 7u);
    EXPECT_NEAR(panda.limits()[0].upper, 2.8973, 1e-9);
    EXPECT_NEAR(panda.limits()[3].upper, -0.0698, 1e-9);
    try {
        KinematicChain::from_urdf(robot("ur5_robot.urdf"), "base_link", "gripper");
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("no chain from 'base_link' to 'gripper' (links: "), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("ee_link"), std::string::npos);
    }
}

// Reachable targets (forward kinematics of random configurations), solved from the middle of the ranges: the
// success rate, and every solution within limits and on target. KDL's LMA with the same restarts is the reference.
TEST(Kinematics, IkSolvesReachableTargetsAtLeastAsOftenAsKdl) {
    for (const Robot& r : robots) {
        const KinematicChain chain = KinematicChain::from_urdf(robot(r.file), r.start, r.end);
        IkOptions options;
        options.timeout = std::chrono::milliseconds(50);  // generous: success must not depend on the machine's speed
        const IkSolver solver(chain, options);
        KDL::ChainIkSolverPos_LMA reference(chain.kdl(), 1e-5, 500);
        std::mt19937_64 random(7);
        int solved = 0, reference_solved = 0;
        const int targets = 300;
        for (int t = 0; t < targets; ++t) {
            const Eigen::Isometry3d target = chain.forward(random_within_limits(chain, random));
            const auto result = solver.solve(target, solver.middle(), static_cast<uint64_t>(t));
            if (result.solution) {
                ++solved;
                const Eigen::VectorXd& q = *result.solution;
                for (std::size_t i = 0; i < chain.dof(); ++i) {
                    if (!chain.limits()[i].bounded) continue;
                    EXPECT_GE(q(static_cast<Eigen::Index>(i)), chain.limits()[i].lower);
                    EXPECT_LE(q(static_cast<Eigen::Index>(i)), chain.limits()[i].upper);
                }
                EXPECT_LT(joints::pose_error(kdl_forward(chain, q), target).norm(), 3e-5);
            }
            KDL::JntArray out(static_cast<unsigned>(chain.dof()));
            KDL::Frame goal;
            for (int row = 0; row < 3; ++row) {
                for (int col = 0; col < 3; ++col) goal.M(row, col) = target.linear()(row, col);
                goal.p(row) = target.translation()(row);
            }
            // KDL ignores joint limits; count its success the same way (one attempt from the middle plus restarts).
            std::mt19937_64 restarts(static_cast<uint64_t>(t));
            for (int attempt = 0; attempt <= options.restarts; ++attempt) {
                const Eigen::VectorXd seed = attempt == 0 ? solver.middle() : random_within_limits(chain, restarts);
                if (reference.CartToJnt(to_kdl(seed), goal, out) >= 0) {
                    ++reference_solved;
                    break;
                }
            }
        }
        const double rate = static_cast<double>(solved) / targets;
        EXPECT_GE(rate, chain.dof() == 6 ? 0.995 : 0.98) << r.file << ": solved " << solved << " of " << targets;
        EXPECT_GE(solved + 3, reference_solved) << r.file << ": KDL LMA solved " << reference_solved;
    }
}

TEST(Kinematics, UnreachableTargetsFailQuicklyWithinTheRestarts) {
    const KinematicChain chain = KinematicChain::from_urdf(robot("ur5_robot.urdf"), "base_link", "ee_link");
    IkOptions options;
    options.timeout = std::chrono::seconds(5);
    const IkSolver solver(chain, options);
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() = Eigen::Vector3d(2.0, 0, 0);  // the UR5 reaches 0.85 m
    const auto result = solver.solve(far, solver.middle(), 3);
    EXPECT_FALSE(result.solution);
    EXPECT_EQ(result.attempts, options.restarts + 1);
    EXPECT_LT(result.iterations, (options.restarts + 1) * options.iterations_per_attempt)
        << "stalled attempts are abandoned early";
}

// The plugin: a reachable candidate is kept with its joint solutions, an unreachable one is discarded.
TEST(JointsPlugin, KeepsReachableCandidatesWithTheirSolutionsAndDiscardsTheRest) {
    const KinematicChain chain = KinematicChain::from_urdf(robot("ur5_robot.urdf"), "base_link", "ee_link");
    Eigen::VectorXd q(6);
    q << 0.3, -1.2, 1.4, -1.8, -1.57, 0.4;
    const Eigen::Isometry3d reachable = chain.forward(q);  // the chain end = the TCP (no tcp_offset)
    const auto plugin = harness::make_instance(GRASP_PLUGIN_FILE, {{"urdf_file", robot("ur5_robot.urdf").string()},
                                                                   {"chain_start", "base_link"},
                                                                   {"chain_end", "ee_link"},
                                                                   {"approach_offset", 0.02}});
    // Object frame = world = robot base.
    const grasp_scoring_context context = harness::make_context({}, {});
    const auto as_candidate = [](const Eigen::Isometry3d& pose) {
        return harness::make_candidate(pose.translation(), Eigen::Quaterniond(pose.linear()));
    };
    Eigen::Isometry3d far = reachable;
    far.translation() *= 4.0;
    const auto& interface = plugin->interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID);
    std::vector<std::string> detail_keys;
    const auto result = harness::score(*plugin, context, {as_candidate(reachable), as_candidate(far)});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    EXPECT_EQ(result.verdicts[0], GRASP_VERDICT_KEEP);
    EXPECT_EQ(result.costs[0], 0.0);
    EXPECT_EQ(result.verdicts[1], 16);
    EXPECT_STREQ(interface.describe_verdict(plugin->raw(), 16), "no IK solution within the joint limits");
}

nlohmann::json ur5(nlohmann::json extra = nlohmann::json::object()) {
    nlohmann::json config{
        {"urdf_file", robot("ur5_robot.urdf").string()}, {"chain_start", "base_link"}, {"chain_end", "ee_link"}};
    config.update(extra);
    return config;
}

dataset::Candidate candidate_at(const Eigen::Isometry3d& pose) {
    return harness::make_candidate(pose.translation(), Eigen::Quaterniond(pose.linear()));
}

// The TCP 12 cm along the chain end's z: the candidate is the TCP, and the joints the plugin reports put the chain
// end 12 cm behind it.
TEST(JointsPlugin, TheTcpOffsetPlacesTheChainEndBehindTheTcp) {
    const KinematicChain chain = KinematicChain::from_urdf(robot("ur5_robot.urdf"), "base_link", "ee_link");
    Eigen::VectorXd q(6);
    q << 0.3, -1.2, 1.4, -1.8, -1.57, 0.4;
    const Eigen::Isometry3d offset(Eigen::Translation3d(0, 0, 0.12));
    const Eigen::Isometry3d tcp = chain.forward(q) * offset;
    const auto plugin = harness::make_instance(
        GRASP_PLUGIN_FILE, ur5({{"approach_offset", 0}, {"tcp_offset", {{"position", {{"z", 0.12}}}}}}));
    const auto result = harness::score(*plugin, harness::make_context({}, {}), {candidate_at(tcp)});
    ASSERT_EQ(result.status, GRASP_OK) << result.message;
    ASSERT_EQ(result.verdicts[0], GRASP_VERDICT_KEEP);
    const std::vector<double>& joints = result.details.at({0, "joints"});
    ASSERT_EQ(joints.size(), 6u);
    const Eigen::Isometry3d reached = chain.forward(Eigen::Map<const Eigen::VectorXd>(joints.data(), 6)) * offset;
    EXPECT_LT((reached.translation() - tcp.translation()).norm(), 1e-4);
    EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * tcp.linear()).angle(), 1e-4);
}

// A grasp the arm reaches whose approach, 50 cm back along the gripper's z, lies beyond its reach (found among random
// joint configurations): discarded with the approach's own reason, not the grasp's.
TEST(JointsPlugin, ACandidateReachableOnlyWithoutItsApproachIsDiscardedForTheApproach) {
    const KinematicChain chain = KinematicChain::from_urdf(robot("ur5_robot.urdf"), "base_link", "ee_link");
    std::mt19937_64 random(3);
    Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
    for (int tries = 0; tries < 10000; ++tries) {
        grasp = chain.forward(random_within_limits(chain, random));
        if ((grasp.translation() - 0.5 * grasp.linear().col(2)).norm() > 1.4) break;  // the UR5 reaches ~0.85 m
    }
    ASSERT_GT((grasp.translation() - 0.5 * grasp.linear().col(2)).norm(), 1.4) << "no such grasp found";
    const auto without = harness::make_instance(GRASP_PLUGIN_FILE, ur5({{"approach_offset", 0}}));
    EXPECT_EQ(harness::score(*without, harness::make_context({}, {}), {candidate_at(grasp)}).verdicts[0],
              GRASP_VERDICT_KEEP);
    const auto with = harness::make_instance(GRASP_PLUGIN_FILE, ur5({{"approach_offset", 0.5}}));
    const auto result = harness::score(*with, harness::make_context({}, {}), {candidate_at(grasp)});
    EXPECT_EQ(result.verdicts[0], 17);
    EXPECT_STREQ(with->interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID).describe_verdict(with->raw(), 17),
                 "no IK solution within the joint limits for the approach pose");
    EXPECT_EQ(result.details.count({0, "approach_joints"}), 0u);
}

// The time cap: a target out of reach is "unreachable" once every restart has failed, but "cut short" when the cap
// ended the restarts first (a timeout far below one iteration) — never mistaken for a proof that it is out of reach.
// insist = 0 (no restart) still solves what the first attempt, from the middle of the joint ranges, reaches.
TEST(JointsPlugin, ATimeoutHitIsItsOwnReasonAndInsistZeroStillSolvesFromTheMiddle) {
    const KinematicChain chain = KinematicChain::from_urdf(robot("ur5_robot.urdf"), "base_link", "ee_link");
    const Eigen::Isometry3d far(Eigen::Translation3d(3.0, 0, 0));
    const auto patient = harness::make_instance(GRASP_PLUGIN_FILE, ur5());
    EXPECT_EQ(harness::score(*patient, harness::make_context({}, {}), {candidate_at(far)}).verdicts[0], 16);
    const auto capped = harness::make_instance(GRASP_PLUGIN_FILE, ur5({{"timeout", 1e-12}}));
    EXPECT_EQ(harness::score(*capped, harness::make_context({}, {}), {candidate_at(far)}).verdicts[0], 18);
    EXPECT_NE(
        std::string(
            capped->interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID).describe_verdict(capped->raw(), 18))
            .find("safety cap"),
        std::string::npos);
    const auto once = harness::make_instance(GRASP_PLUGIN_FILE, ur5({{"insist", 0}, {"approach_offset", 0}}));
    EXPECT_EQ(harness::score(*once, harness::make_context({}, {}),
                             {candidate_at(chain.forward(IkSolver(chain, IkOptions{}).middle()))})
                  .verdicts[0],
              GRASP_VERDICT_KEEP)
        << "the middle of the ranges is reached from the middle";
}

TEST(JointsPlugin, BadRobotDescriptionsAndSettingsAreRefusedWithTheirKey) {
    harness::TemporaryFolder folder;
    const auto broken = folder.path() / "broken.urdf";
    std::ofstream(broken) << "<robot name='r'><link name='a'/><joint name='j' type='revolute'><parent link='a'/>";
    const auto refusal = [](const nlohmann::json& config) {
        return harness::creation_refusal(GRASP_PLUGIN_FILE, config);
    };
    EXPECT_NE(refusal(ur5({{"urdf_file", broken.string()}})).find(broken.string()), std::string::npos)
        << refusal(ur5({{"urdf_file", broken.string()}}));
    EXPECT_NE(refusal(ur5({{"urdf_file", (folder.path() / "absent.urdf").string()}})).find("does not exist"),
              std::string::npos);
    EXPECT_NE(refusal(ur5({{"urdf_param", "x"}})).find("urdf_param: give urdf_file or urdf_param, not both"),
              std::string::npos);
    EXPECT_NE(
        refusal(ur5({{"tcp_offset", {{"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 0}}}}}})).find("tcp_offset"),
        std::string::npos);
}

TEST(JointsPlugin, TheThesisUrdfParamIsAcceptedWhenItNamesAFileAndExplainedWhenNot) {
    EXPECT_NO_THROW(harness::make_instance(
        GRASP_PLUGIN_FILE,
        {{"urdf_param", robot("ur5_robot.urdf").string()}, {"chain_start", "base_link"}, {"chain_end", "ee_link"}}));
    try {
        harness::make_instance(
            GRASP_PLUGIN_FILE,
            {{"urdf_param", "/robot_description"}, {"chain_start", "base_link"}, {"chain_end", "gripper_urdf"}});
        FAIL() << "expected a PluginError";
    } catch (const plugins::PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("a ROS parameter cannot be read here"), std::string::npos) << e.what();
    }
    try {
        harness::make_instance(
            GRASP_PLUGIN_FILE,
            {{"urdf_file", robot("ur5_robot.urdf").string()}, {"chain_start", "base_link"}, {"chain_end", "tool0"}});
        FAIL() << "expected a PluginError";
    } catch (const plugins::PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("no chain from 'base_link' to 'tool0'"), std::string::npos) << e.what();
    }
}

}  // namespace
