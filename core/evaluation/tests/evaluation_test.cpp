// evaluate() on a fake physics::Engine: what the evaluation asks of physics for each candidate, without MuJoCo.
#include <grasp/evaluation/evaluation.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace grasp;

// An engine whose simulations record the scene they were built from; the hand never meets the object.
class RecordingEngine : public physics::Engine {
public:
    std::string name() const override { return "recording"; }
    std::unique_ptr<physics::Simulation> create(const physics::Scene& scene) const override {
        scenes.push_back(scene);
        return std::make_unique<Still>(scene);
    }
    double volume(const physics::ObjectModel&) const override { return 1e-5; }
    mutable std::vector<physics::Scene> scenes;

private:
    class Still : public physics::Simulation {
    public:
        explicit Still(const physics::Scene& scene) : object_(scene.object_in_world), hand_(scene.hand_in_world) {}
        void move_hand(const geometry::Pose& tcp) override { hand_ = tcp; }
        void grip(double) override {}
        void set_gravity(bool) override {}
        void push_object(const Eigen::Vector3d&) override {}
        void step(double seconds) override { time_ += seconds; }
        double time() const override { return time_; }
        geometry::Pose object_pose() const override { return object_; }
        geometry::Pose hand_pose() const override { return hand_; }
        double opening_m() const override { return 0.0; }
        physics::Contacts contacts() const override { return {}; }

    private:
        geometry::Pose object_, hand_;
        double time_ = 0.0;
    };
};

class EvaluationTest : public ::testing::Test {
protected:
    // One candidate 0.2 m above the rod, pointing down at it, with these gripper type and parameters.
    evaluation::Report evaluate_one(int gripper_type, const std::string& parameters, const std::string& stages) {
        const fs::path dataset = folder.path() / "one.yaml";
        std::ofstream(dataset) << "candidate_0:\n  method: {type: 3}\n  gripper: {type: " << gripper_type
                               << ", parameters: " << parameters
                               << ", DOFs: []}\n  position: {x: 0.0, y: 0.0, z: 0.2}\n"
                                  "  orientation: {x: 1.0, y: 0.0, z: 0.0, w: 0.0}\n";
        const fs::path file = folder.path() / "evaluation.yaml";
        std::ofstream(file) << "datasets: [one.yaml]\nobject: {mesh: meshes/cylinder.stl, mesh_scale: 0.012, "
                               "mass_kg: 0.1}\ngripper: grippers/robotiq_2f_85.yaml\nsupport: none\nstages: "
                            << stages << "\ntrials: 1\nfriction: 0.8\n";
        return evaluation::evaluate(evaluation::read_evaluation_file(file), engine, registry);
    }

    harness::TemporaryFolder folder;
    RecordingEngine engine;
    const dataset::Registry registry = dataset::Registry::load(harness::source_dir() / "configs" / "registry.yaml");
};

// pneumatic_two_finger lays its parameters out as [pre_grasp_width, grasp_width, release_width]: a grasp wider
// than the 2F-85's 85 mm stroke is outside it, read by name, not by parallel_two_finger's slot 3.
TEST_F(EvaluationTest, APneumaticGraspWiderThanTheStrokeIsPredictedOutsideIt) {
    const evaluation::Report report = evaluate_one(2, "[0.05, 0.095, 0.12]", "[prediction]");
    ASSERT_EQ(report.datasets.size(), 1U);
    const auto& outcomes = report.datasets[0].candidates.at(0).outcomes;
    EXPECT_EQ(outcomes.count("OUTSIDE_STROKE"), 1U) << "predicted as " << outcomes.begin()->first;
    EXPECT_TRUE(engine.scenes.empty()) << "a prediction needs no physics";
}

// The jaw pre-opens at the candidate's pre-grasp width, for each layout: 50 mm here, not the 120 mm release width.
TEST_F(EvaluationTest, EachLayoutPreOpensAtItsPreGraspWidth) {
    evaluate_one(2, "[0.05, 0.03, 0.12]", "[prediction, reaching]");
    ASSERT_FALSE(engine.scenes.empty());
    ASSERT_TRUE(engine.scenes.front().opening_m.has_value());
    EXPECT_DOUBLE_EQ(*engine.scenes.front().opening_m, 0.05);
    engine.scenes.clear();
    evaluate_one(1, "[125, 0.1, 0.06, 0.03, 0.08, 0]", "[prediction, reaching]");
    ASSERT_FALSE(engine.scenes.empty());
    ASSERT_TRUE(engine.scenes.front().opening_m.has_value());
    EXPECT_DOUBLE_EQ(*engine.scenes.front().opening_m, 0.06);
}

// The evaluation file given as its own dataset holds no candidate: "0 of 0 trials" and exit 0 said nothing.
TEST_F(EvaluationTest, ADatasetWithoutCandidatesIsRefusedByName) {
    const fs::path file = folder.path() / "evaluation.yaml";
    std::ofstream(file) << "datasets: [evaluation.yaml]\nobject: {mesh: meshes/cylinder.stl, mesh_scale: 0.012, "
                           "mass_kg: 0.1}\ngripper: grippers/robotiq_2f_85.yaml\nstages: [prediction]\n";
    try {
        evaluation::evaluate(evaluation::read_evaluation_file(file), engine, registry);
        FAIL() << "judged nothing and said it was done";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("evaluation.yaml"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nothing to judge"), std::string::npos) << e.what();
    }
}

}  // namespace
