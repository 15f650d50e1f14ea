// Trial logs from a real robot: what a trial judged, and every mistake named with its line and key.
#include <grasp/evaluation/trial_log.hpp>

#include "strict_file_test.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

using namespace grasp::evaluation;
namespace fs = std::filesystem;

class TrialLogTest : public StrictFileTest {
protected:
    TrialLogTest() : StrictFileTest("log.yaml", [](const fs::path& file) { read_trial_log(file); }) {}
};

TEST_F(TrialLogTest, ALogReadsAsWritten) {
    const TrialLog log =
        read_trial_log(write("format: grasp-trial-log/1\ndataset: some/where/bracket.yaml\n"
                             "trials:\n"
                             "  - {candidate: candidate_12, outcome: SUCCESS, reached: handling,"
                             " slip_mm: 1.2, time_s: 14.3, note: fresh pads}\n"
                             "  - candidate: candidate_3\n    outcome: DROPPED_ON_HOLD\n"
                             "    reached: holding\n"));
    EXPECT_EQ(log.dataset, "bracket.yaml") << "a dataset is matched by its file name";
    ASSERT_EQ(log.trials.size(), 2u);
    EXPECT_EQ(log.trials[0].candidate, "candidate_12");
    EXPECT_EQ(log.trials[0].outcome, Outcome::success);
    EXPECT_EQ(log.trials[0].slip_mm, 1.2);
    EXPECT_EQ(log.trials[0].note, "fresh pads");
    EXPECT_EQ(log.trials[1].outcome, Outcome::dropped_on_hold);
    EXPECT_EQ(log.trials[1].line, 5);
    EXPECT_FALSE(log.trials[1].time_s);
}

// A trial judges the stages it reached and the one it failed in; a cell that stopped after the hold says nothing of
// handling.
TEST_F(TrialLogTest, ATrialJudgesTheStagesItReachedOrFailedIn) {
    LoggedTrial held;
    held.outcome = Outcome::success;
    held.reached = Phase::holding;
    EXPECT_TRUE(held.judged(Phase::reaching) && held.passed(Phase::reaching));
    EXPECT_TRUE(held.judged(Phase::holding) && held.passed(Phase::holding));
    EXPECT_FALSE(held.judged(Phase::handling));
    LoggedTrial dropped;
    dropped.outcome = Outcome::dropped_on_hold;
    dropped.reached = Phase::holding;
    EXPECT_TRUE(dropped.passed(Phase::reaching));
    EXPECT_TRUE(dropped.judged(Phase::holding));
    EXPECT_FALSE(dropped.passed(Phase::holding));
    EXPECT_TRUE(dropped.judged(Phase::handling)) << "it failed before handling: a failure there too";
    EXPECT_FALSE(dropped.passed(Phase::handling));
}

TEST_F(TrialLogTest, MistakesAreNamedWithTheirLineAndKey) {
    const std::string file = (folder.path() / "log.yaml").string();
    const std::string text = refusal(
        "format: grasp-trial-log/2\n"                                      // 1
        "trials:\n"                                                        // 2
        "  - {candidate: candidate_1, outcome: HELD, reached: holding}\n"  // 3
        "  - {candidate: candidate_2, outcome: DROPPED_ON_HOLD, reached: reaching}\n"
        "  - {candidate: 12, outcome: SUCCESS, reached: handling}\n"  // 5
        "  - {candidate: candidate_3, outcome: SUCCESS, reached: handling, slip_mm: -1,"
        " speed: 2}\n"    // 6
        "robot: ur5\n");  // 7
    for (const std::string& expected :
         {file + ":1:9: error: format: expected grasp-trial-log/1",
          file + ":3:39: error: trials/0/outcome: expected an outcome code",
          file + ":4:65: error: trials/1/reached: DROPPED_ON_HOLD fails in holding, after the phase reached",
          file + ":5:17: error: trials/2/candidate: expected a candidate's key (candidate_<id>)",
          file + ":6:76: error: trials/3/slip_mm: must be at least 0 mm",
          file + ":6:80: error: trials/3/speed: unknown key",
          file + ":7:1: error: robot: unknown key (known keys: format, dataset, trials)"}) {
        EXPECT_NE(text.find(expected), std::string::npos) << "expected: " << expected << "\nin:\n" << text;
    }
    EXPECT_LT(text.find(":1:9:"), text.find(":7:1:")) << "in the file's order";
}

// Found by fuzz_configs: a list as a key reached yaml-cpp's conversion, whose error named no file.
TEST_F(TrialLogTest, AListAsAKeyIsRefusedAtItsLine) {
    const std::string file = (folder.path() / "log.yaml").string();
    const std::string text = refusal("format: grasp-trial-log/1\ntrials: []\n? - a\n: 1\n");
    EXPECT_NE(text.find(file + ":3:3: error: expected a key's name, not a list or mapping as a key"), std::string::npos)
        << text;
}

}  // namespace
