// The teaching journal: what was acknowledged survives a reopen, a torn last record and kill -9; anything else that is
// unreadable is refused with its line, and the grasp arithmetic of docs/domain.md §4.
#include <grasp/teaching/journal.hpp>

#include <grasp/util/diagnostic.hpp>
#include <grasp/util/file_text.hpp>
#include <grasp/util/process.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <limits>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace grasp;
using teaching::Journal;
using teaching::TaughtGrasp;

TaughtGrasp grasp_at(double x) {
    TaughtGrasp g;
    g.candidate.method_type = 2;
    g.candidate.gripper_type = 1;
    g.candidate.gripper_parameters = {125, 0.085, 0.14, 0.11, 0.14};
    g.candidate.pose.position = {x, 0.01, 0.02};
    g.tool_in_world.position = {x, 0, 0.5};
    return g;
}

// JSON has no NaN: a journal that took one would write null and refuse itself at the next start.
TEST(Journal, AGraspWithANonFiniteNumberIsRefusedAndNothingIsWritten) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    Journal journal(file);
    journal.add(grasp_at(0.1));
    TaughtGrasp broken = grasp_at(0.2);
    broken.candidate.gripper_parameters[1] = std::numeric_limits<double>::quiet_NaN();
    try {
        journal.add(broken);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "refusing to journal a grasp whose candidate/gripper/parameters/1 is not finite");
    }
    TaughtGrasp far = grasp_at(0.3);
    far.object_in_world.position.x() = std::numeric_limits<double>::infinity();
    EXPECT_THROW(journal.add(far), std::invalid_argument);
    EXPECT_EQ(journal.add(grasp_at(0.4)).sequence, 2u) << "a refusal uses no sequence number";
    Journal reopened(file);
    ASSERT_EQ(reopened.grasps().size(), 2u);
}

TEST(Journal, GraspsSurviveAReopenAndRemovalsToo) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "session" / "journal.jsonl";
    {
        Journal journal(file);
        EXPECT_EQ(journal.add(grasp_at(0.1)).sequence, 1u);
        journal.add(grasp_at(0.2));
        journal.add(grasp_at(0.3));
        const auto removed = journal.remove_last();
        ASSERT_TRUE(removed);
        EXPECT_EQ(removed->sequence, 3u);
    }
    Journal journal(file);
    ASSERT_EQ(journal.grasps().size(), 2u);
    EXPECT_EQ(journal.grasps()[1].candidate.pose.position.x(), 0.2) << "numbers round-trip exactly";
    EXPECT_EQ(journal.add(grasp_at(0.4)).sequence, 4u) << "a removed grasp's number is not reused";
    const dataset::Dataset d = journal.dataset();
    ASSERT_EQ(d.candidates.size(), 3u);
    EXPECT_EQ(d.candidates[1].id, "candidate_2") << "export ids follow the sequence, also after a cancel";
    EXPECT_EQ(d.candidates[2].id, "candidate_4");
    EXPECT_EQ(d.candidates[2].method_type, 2);
}

// The journal's records are versioned apart from the API's shape of a grasp, so a change to GET /grasps never turns
// a journal an earlier graspd wrote into one that does not read.
TEST(Journal, RecordsCarryTheirFormatVersionAndOlderOnesStillRead) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    { Journal(file).add(grasp_at(0.1)); }
    const std::string written = grasp::read_whole_file(file);
    EXPECT_EQ(written.rfind("{\"grasp\":", 0), 0u) << written;
    EXPECT_NE(written.find("\"v\":1"), std::string::npos) << written;
    EXPECT_EQ(written.find("\"id\""), std::string::npos) << "the API's export id is not the file's business";

    std::string unversioned = written;
    unversioned.erase(unversioned.find(",\"v\":1"), 6);
    std::ofstream(file, std::ios::trunc) << unversioned;
    EXPECT_EQ(Journal(file).grasps().size(), 1u) << "a record from before versioning is version 1";

    std::ofstream(file, std::ios::app) << "{\"op\":\"remove\",\"sequence\":1,\"v\":2}\n";
    try {
        Journal refused(file);
        ADD_FAILURE() << "read a record of a later format";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(":2:1:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("a record of journal format 2; this graspd reads 1"), std::string::npos)
            << e.what();
    }
}

TEST(Journal, ATornLastRecordIsMovedAsideWithAWarning) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    {
        Journal journal(file);
        journal.add(grasp_at(0.1));
    }
    std::ofstream(file, std::ios::app) << R"({"op":"add","grasp":{"sequ)";
    std::vector<Diagnostic> warnings;
    Journal journal(file, &warnings);
    EXPECT_EQ(journal.grasps().size(), 1u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].to_string().find("journal.jsonl:2"), std::string::npos) << warnings[0].to_string();
    journal.add(grasp_at(0.2));
    EXPECT_EQ(Journal(file).grasps().size(), 2u) << "the torn bytes were cut, so the next record starts clean";
    std::ifstream aside(folder.path() / "journal.jsonl.torn");
    std::string kept((std::istreambuf_iterator<char>(aside)), std::istreambuf_iterator<char>());
    EXPECT_EQ(kept, R"({"op":"add","grasp":{"sequ)") << "no byte is destroyed: the torn tail is moved aside";
    EXPECT_NE(warnings[0].message.find("journal.jsonl.torn"), std::string::npos) << warnings[0].message;
}

// A record complete but for its newline was written whole; only the line end is missing. It is kept.
TEST(Journal, ALastRecordMissingOnlyItsNewlineIsKept) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    std::string second;
    {
        Journal journal(file);
        journal.add(grasp_at(0.1));
        journal.add(grasp_at(0.2));
    }
    std::filesystem::resize_file(file, std::filesystem::file_size(file) - 1);  // the last '\n'
    std::vector<Diagnostic> warnings;
    {
        Journal journal(file, &warnings);
        ASSERT_EQ(journal.grasps().size(), 2u);
        EXPECT_TRUE(warnings.empty()) << warnings.front().to_string();
        journal.add(grasp_at(0.3));
    }
    EXPECT_EQ(Journal(file).grasps().size(), 3u) << "the next record starts on a line of its own";
    EXPECT_FALSE(std::filesystem::exists(folder.path() / "journal.jsonl.torn"));
}

TEST(Journal, ACorruptRecordInTheMiddleIsRefusedWithItsLine) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    {
        Journal journal(file);
        journal.add(grasp_at(0.1));
    }
    std::ofstream(file, std::ios::app) << "{not json}\n";  // complete, so written whole: corruption, not a crash
    try {
        Journal journal(file);
        FAIL() << "a corrupt journal was opened";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("journal.jsonl:2"), std::string::npos) << e.what();
    }
}

// A change journaled but never answered (graspd killed in between) is known after the restart; an answered one is
// not, so that a tool waiting for an answer gets the one that matches what is stored.
TEST(Journal, TheLastUnansweredChangeSurvivesAReopenAndAnAnswerClearsIt) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    {
        Journal journal(file);
        journal.add(grasp_at(0.1));
        journal.mark_answered();
        journal.add(grasp_at(0.2));
    }
    {
        Journal journal(file);
        ASSERT_TRUE(journal.unanswered());
        EXPECT_EQ(journal.unanswered()->change, teaching::Unanswered::Change::added);
        EXPECT_EQ(journal.unanswered()->sequence, 2u);
        journal.mark_answered();
        journal.remove_last();
    }
    {
        Journal journal(file);
        ASSERT_TRUE(journal.unanswered());
        EXPECT_EQ(journal.unanswered()->change, teaching::Unanswered::Change::removed);
        journal.mark_answered();
    }
    EXPECT_FALSE(Journal(file).unanswered());
    EXPECT_EQ(Journal(file).grasps().size(), 1u);
}

// Records that a journal of ours never holds: a sequence number used twice, a zero quaternion.
TEST(Journal, ARepeatedSequenceOrAZeroQuaternionIsRefusedWithItsLine) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    {
        Journal journal(file);
        journal.add(grasp_at(0.1));
    }
    std::string first;
    std::getline(std::ifstream(file), first);
    auto refused = [&](const std::string& second) {
        std::ofstream(file, std::ios::trunc) << first << "\n" << second << "\n";
        try {
            Journal journal(file);
            return std::string("opened");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
    };
    const std::string repeated = refused(first);
    EXPECT_NE(repeated.find("journal.jsonl:2"), std::string::npos) << repeated;
    EXPECT_NE(repeated.find("sequence numbers only grow"), std::string::npos) << repeated;
    std::string zero = first;
    const std::size_t at = zero.find("\"sequence\":1");
    ASSERT_NE(at, std::string::npos) << first;
    zero.replace(at, 12, "\"sequence\":2");
    const std::size_t orientation = zero.find("\"orientation\":[0.0,0.0,0.0,1.0]");
    ASSERT_NE(orientation, std::string::npos) << first;
    zero.replace(orientation, 31, "\"orientation\":[0.0,0.0,0.0,0.0]");
    const std::string zeroed = refused(zero);
    EXPECT_NE(zeroed.find("journal.jsonl:2"), std::string::npos) << zeroed;
    EXPECT_NE(zeroed.find("non-zero quaternion"), std::string::npos) << zeroed;
}

// SIGKILL leaves the page cache alone, so this proves the order (written before acknowledged), not durability: the
// power-loss test below proves the sync.
TEST(Journal, EveryAcknowledgedGraspIsWrittenBeforeItsAcknowledgementSoAKillNineKeepsIt) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    int acks[2];
    ASSERT_EQ(::pipe(acks), 0);
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(acks[0]);
        Journal journal(file);
        for (int i = 0;; ++i) {
            const uint64_t sequence = journal.add(grasp_at(0.001 * i)).sequence;
            if (i % 7 == 6) journal.remove_last();
            const uint64_t kept = journal.grasps().size();
            [[maybe_unused]] auto n = ::write(acks[1], &kept, sizeof kept);  // "success" told to the tool
            (void)sequence;
        }
    }
    ::close(acks[1]);
    uint64_t acknowledged = 0, value = 0;
    for (int i = 0; i < 40 && ::read(acks[0], &value, sizeof value) == sizeof value; ++i) acknowledged = value;
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    // What the child acknowledged before it died and this side had not read yet is acknowledged too.
    while (::read(acks[0], &value, sizeof value) == sizeof value) acknowledged = value;
    ::close(acks[0]);
    ASSERT_GT(acknowledged, 20u);
    std::vector<Diagnostic> warnings;
    const Journal journal(file, &warnings);
    EXPECT_GE(journal.grasps().size(), acknowledged) << "at most the one being written when it died is extra";
    EXPECT_LE(journal.grasps().size(), acknowledged + 1);
}

// Power loss keeps only what was synced. Every system call of a process writing the journal is traced (strace): no
// acknowledgement may be written while a journal write is not yet followed by fdatasync/fsync of the journal, and
// each acknowledgement must follow a synced write. With the kernel's promise for fdatasync, that is what survives.
TEST(Journal, NoAcknowledgementPrecedesTheSyncOfWhatItAcknowledges) {
    const char* strace = "/usr/bin/strace";
    if (!std::filesystem::exists(strace)) GTEST_SKIP() << "strace is not installed (scripts/install-deps.sh adds it)";
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    const auto trace = folder.path() / "trace.txt";
    const ProcessResult run = run_process({strace, "-f", "-qq", "-e", "trace=openat,write,fdatasync,fsync", "-o",
                                           trace.string(), GRASP_JOURNAL_WRITER, file.string(), "20"},
                                          {std::chrono::seconds(120), {}});
    if (run.exit_code != 0 && run.standard_error.find("ptrace") != std::string::npos) {
        GTEST_SKIP() << "this machine does not allow tracing: " << run.standard_error;
    }
    ASSERT_EQ(run.exit_code, 0) << run.standard_error;
    std::ifstream lines(trace);
    std::string journal_fd, line;
    int acknowledgements = 0;
    bool unsynced = false, synced_since_ack = false;
    for (int number = 1; std::getline(lines, line); ++number) {
        const std::size_t call = line.find_first_not_of(' ', line.find(' '));  // after the pid, padded with spaces
        const auto is = [&](const std::string& prefix) { return line.compare(call, prefix.size(), prefix) == 0; };
        if (is("openat(") && line.find("\"" + file.string() + "\"") != std::string::npos) {
            journal_fd = line.substr(line.rfind("= ") + 2);
        } else if (!journal_fd.empty() && is("write(" + journal_fd + ",")) {
            unsynced = true;
        } else if (!journal_fd.empty() && (is("fdatasync(" + journal_fd + ")") || is("fsync(" + journal_fd + ")"))) {
            synced_since_ack = synced_since_ack || unsynced;
            unsynced = false;
        } else if (is("write(1, \"ACK ")) {
            ++acknowledgements;
            EXPECT_FALSE(unsynced) << "trace line " << number << ": acknowledged before the sync: " << line;
            EXPECT_TRUE(synced_since_ack) << "trace line " << number << ": acknowledged nothing synced: " << line;
            synced_since_ack = false;
        }
    }
    EXPECT_FALSE(journal_fd.empty()) << "the journal was never opened in the trace";
    EXPECT_EQ(acknowledgements, 20);
    EXPECT_EQ(Journal(file).grasps().size(), 20u - 20u / 7);
}

// A write cut short (the disk full, a file size limit) left half a record at the end, and the next record was
// appended after it: the journal then refused itself at the next start, and every grasp in it with it. A failed
// append must leave the journal as it was.
TEST(Journal, AWriteCutShortLeavesTheJournalAsItWas) {
    harness::TemporaryFolder folder;
    const auto file = folder.path() / "journal.jsonl";
    Journal journal(file);
    journal.add(grasp_at(0.1));
    const auto size = std::filesystem::file_size(file);
    // Room for a third of the next record: the kernel writes that much, then refuses the rest.
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit old_limit{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    rlimit limit = old_limit;
    limit.rlim_cur = size + size / 3;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limit), 0);
    EXPECT_THROW(journal.add(grasp_at(0.2)), std::exception);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    std::signal(SIGXFSZ, old_handler);
    EXPECT_EQ(std::filesystem::file_size(file), size) << "the half record is gone";
    EXPECT_EQ(journal.grasps().size(), 1u);
    journal.add(grasp_at(0.3));
    std::vector<Diagnostic> warnings;
    const Journal reopened(file, &warnings);
    ASSERT_EQ(reopened.grasps().size(), 2u);
    EXPECT_EQ(reopened.grasps()[1].candidate.pose.position.x(), 0.3);
    EXPECT_TRUE(warnings.empty()) << warnings.front().to_string();
}

TEST(Journal, TheGraspIsTheToolInTheObjectFrame) {
    geometry::Pose object{{1.0, 0.0, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))};
    geometry::Pose tcp{{1.0, 0.2, 0.1}, object.orientation};
    const geometry::Pose grasp = teaching::grasp_in_object(tcp, object);
    EXPECT_TRUE(grasp.position.isApprox(Eigen::Vector3d(0.2, 0.0, 0.1), 1e-12)) << grasp.position.transpose();
    EXPECT_NEAR(grasp.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
    EXPECT_TRUE((object * grasp).position.isApprox(tcp.position, 1e-12)) << "and back";
}

}  // namespace
