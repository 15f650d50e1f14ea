#include <grasp/teaching/journal.hpp>

#include <grasp/dataset/candidate_json.hpp>
#include <grasp/geometry/pose_json.hpp>
#include <grasp/util/atomic_file.hpp>

#include <cerrno>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <sys/stat.h>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace grasp::teaching {

using nlohmann::json;

namespace {

// The journal's record format: "v" in every record. Records without one were written before it was versioned and
// are of version 1.
constexpr int journal_version = 1;

// A grasp as the journal file holds it (version journal_version): apart from the API's shape (to_json), so that an
// API change never changes what a journal written by an earlier graspd reads as.
json grasp_record(const TaughtGrasp& g) {
    json candidate = geometry::pose_to_json(g.candidate.pose);
    candidate["method"] = g.candidate.method_type;
    candidate["gripper"] = g.candidate.gripper_type;
    candidate["parameters"] = g.candidate.gripper_parameters;
    candidate["dofs"] = g.candidate.dofs;
    candidate["parent_frame_id"] = g.candidate.parent_frame_id;
    return {{"sequence", g.sequence},
            {"candidate", std::move(candidate)},
            {"tool_in_world", geometry::pose_to_json(g.tool_in_world)},
            {"object_in_world", geometry::pose_to_json(g.object_in_world)},
            {"tool_quality", g.tool_quality},
            {"object_quality", g.object_quality},
            {"taught_at", g.taught_at}};
}

TaughtGrasp grasp_from(const json& j) {
    TaughtGrasp g;
    g.sequence = j.at("sequence").get<uint64_t>();
    const json& c = j.at("candidate");
    g.candidate.method_type = c.at("method").get<int>();
    g.candidate.gripper_type = c.at("gripper").get<int>();
    g.candidate.gripper_parameters = c.at("parameters").get<std::vector<double>>();
    g.candidate.dofs = c.at("dofs").get<std::vector<double>>();
    g.candidate.parent_frame_id = c.at("parent_frame_id").get<std::string>();
    g.candidate.pose =
        geometry::pose_from_json({{"position", c.at("position")}, {"orientation", c.at("orientation")}}, "candidate");
    g.tool_in_world = geometry::pose_from_json(j.at("tool_in_world"), "tool_in_world");
    g.object_in_world = geometry::pose_from_json(j.at("object_in_world"), "object_in_world");
    g.tool_quality = j.value("tool_quality", 0.0);
    g.object_quality = j.value("object_quality", 0.0);
    g.taught_at = j.value("taught_at", "");
    return g;
}

std::string utc_now() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&now, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
    throw std::system_error(errno, std::generic_category(), what + " " + file.string());
}

}  // namespace

geometry::Pose grasp_in_object(const geometry::Pose& tcp_in_world, const geometry::Pose& object_in_world) {
    return object_in_world.inverse() * tcp_in_world;
}

Journal::Journal(std::filesystem::path file, std::vector<Diagnostic>* warnings) : file_(std::move(file)) {
    if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path());
    const bool existed = std::filesystem::exists(file_);
    if (existed) replay(warnings);
    fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) fail(file_, "cannot open the journal");
    if (!existed) {  // the new name must survive a crash too: sync the folder that holds it
        const int dir = ::open(file_.has_parent_path() ? file_.parent_path().c_str() : ".", O_RDONLY | O_DIRECTORY);
        if (dir >= 0) {
            ::fsync(dir);
            ::close(dir);
        }
    }
}

Journal::~Journal() {
    if (fd_ >= 0) ::close(fd_);
}

void Journal::replay(std::vector<Diagnostic>* warnings) {
    std::ifstream in(file_, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::size_t start = 0;
    int line = 0;
    std::size_t good_end = 0;
    while (start < text.size()) {
        ++line;
        const std::size_t end = text.find('\n', start);
        const bool complete = end != std::string::npos;
        const std::string record_text = text.substr(start, complete ? end - start : std::string::npos);
        try {
            apply(json::parse(record_text));
        } catch (const std::exception& e) {
            if (!complete) {  // torn by a crash mid-write: it was never acknowledged, so no grasp is lost
                std::filesystem::path aside = file_.string() + ".torn";
                for (int n = 2; std::filesystem::exists(aside); ++n)
                    aside = file_.string() + ".torn." + std::to_string(n);
                write_file_atomically(aside, record_text);
                if (warnings) {
                    warnings->push_back(
                        {Severity::warning,
                         {file_, line, 1},
                         "",
                         "an unfinished last record (a crash while writing it) was moved to " + aside.string()});
                }
                std::filesystem::resize_file(file_, good_end);
                return;
            }
            throw InputError(
                {{Severity::error, {file_, line, 1}, "", std::string("unreadable journal record: ") + e.what()}});
        }
        if (!complete) {  // the record was written whole but for its line end: end the line so the next one starts
            std::ofstream(file_, std::ios::binary | std::ios::app) << '\n';
            return;
        }
        start = end + 1;
        good_end = start;
    }
}

void Journal::apply(const json& record) {
    const int version = record.value("v", 1);
    if (version != journal_version) {
        throw std::invalid_argument("a record of journal format " + std::to_string(version) + "; this graspd reads " +
                                    std::to_string(journal_version));
    }
    const std::string op = record.at("op").get<std::string>();
    if (op == "add") {
        TaughtGrasp g = grasp_from(record.at("grasp"));
        // Sequences only grow (a removed grasp's number is not reused): anything else is not a journal we wrote.
        if (g.sequence <= last_sequence_) {
            throw std::invalid_argument("adds grasp " + std::to_string(g.sequence) + " after grasp " +
                                        std::to_string(last_sequence_) + " (sequence numbers only grow)");
        }
        last_sequence_ = g.sequence;
        unanswered_ = Unanswered{Unanswered::Change::added, g.sequence};
        grasps_.push_back(std::move(g));
    } else if (op == "remove") {
        const uint64_t sequence = record.at("sequence").get<uint64_t>();
        if (grasps_.empty() || grasps_.back().sequence != sequence) {
            throw std::invalid_argument("removes grasp " + std::to_string(sequence) + ", not the last one");
        }
        grasps_.pop_back();
        unanswered_ = Unanswered{Unanswered::Change::removed, sequence};
    } else if (op == "answered") {
        const uint64_t sequence = record.at("sequence").get<uint64_t>();
        if (!unanswered_ || unanswered_->sequence != sequence) {
            throw std::invalid_argument("answers grasp " + std::to_string(sequence) + ", not the last change");
        }
        unanswered_.reset();
    } else {
        throw std::invalid_argument("unknown op '" + op + "'");
    }
}

void Journal::append(const json& record) {
    if (damaged_) fail(file_, "a failed write could not be undone: the journal takes nothing more until restarted");
    const std::string line = record.dump() + "\n";
    struct stat before {};
    if (::fstat(fd_, &before) != 0) fail(file_, "cannot read the journal's size");
    // A record written in part would join the next one into a line no replay can read (found by
    // Journal.AWriteCutShortLeavesTheJournalAsItWas): a failed append is cut back off.
    const auto undo = [&](const std::string& what) {
        const int error = errno;
        if (::ftruncate(fd_, before.st_size) != 0) damaged_ = true;
        errno = error;
        fail(file_, what);
    };
    std::size_t written = 0;
    while (written < line.size()) {
        const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) undo("cannot write the journal");
        written += static_cast<std::size_t>(n);
    }
    if (::fdatasync(fd_) != 0) undo("cannot sync the journal");
}

namespace {

// The first number of the grasp that JSON cannot hold (NaN or infinite), by its key in the record.
std::optional<std::string> non_finite(const TaughtGrasp& g) {
    auto pose = [](const geometry::Pose& p) { return p.position.allFinite() && p.orientation.coeffs().allFinite(); };
    if (!pose(g.candidate.pose)) return "candidate pose";
    for (std::size_t i = 0; i < g.candidate.gripper_parameters.size(); ++i) {
        if (!std::isfinite(g.candidate.gripper_parameters[i]))
            return "candidate/gripper/parameters/" + std::to_string(i);
    }
    for (std::size_t i = 0; i < g.candidate.dofs.size(); ++i) {
        if (!std::isfinite(g.candidate.dofs[i])) return "candidate/gripper/DOFs/" + std::to_string(i);
    }
    if (!pose(g.tool_in_world)) return "tool_in_world";
    if (!pose(g.object_in_world)) return "object_in_world";
    if (!std::isfinite(g.tool_quality) || !std::isfinite(g.object_quality)) return "pose quality";
    return std::nullopt;
}

}  // namespace

const TaughtGrasp& Journal::add(TaughtGrasp grasp) {
    if (const auto field = non_finite(grasp)) {
        throw std::invalid_argument("refusing to journal a grasp whose " + *field + " is not finite");
    }
    grasp.sequence = ++last_sequence_;
    if (grasp.taught_at.empty()) grasp.taught_at = utc_now();
    append({{"v", journal_version}, {"op", "add"}, {"grasp", grasp_record(grasp)}});
    unanswered_ = Unanswered{Unanswered::Change::added, grasp.sequence};
    grasps_.push_back(std::move(grasp));
    return grasps_.back();
}

std::optional<TaughtGrasp> Journal::remove_last() {
    if (grasps_.empty()) return std::nullopt;
    append({{"v", journal_version}, {"op", "remove"}, {"sequence", grasps_.back().sequence}});
    TaughtGrasp removed = std::move(grasps_.back());
    grasps_.pop_back();
    unanswered_ = Unanswered{Unanswered::Change::removed, removed.sequence};
    return removed;
}

void Journal::mark_answered() {
    if (!unanswered_) return;
    append({{"v", journal_version}, {"op", "answered"}, {"sequence", unanswered_->sequence}});
    unanswered_.reset();
}

dataset::Dataset Journal::dataset() const {
    dataset::Dataset d;
    for (const TaughtGrasp& g : grasps_) d.candidates.push_back(exported_candidate(g));
    return d;
}

dataset::Candidate exported_candidate(const TaughtGrasp& grasp) {
    dataset::Candidate c = grasp.candidate;
    c.id = dataset::candidate_id(grasp.sequence);
    return c;
}

json to_json(const TaughtGrasp& g) {
    return {{"sequence", g.sequence},
            {"candidate", dataset::to_json(exported_candidate(g))},
            {"tool_in_world", geometry::pose_to_json(g.tool_in_world)},
            {"object_in_world", geometry::pose_to_json(g.object_in_world)},
            {"tool_quality", g.tool_quality},
            {"object_quality", g.object_quality},
            {"taught_at", g.taught_at}};
}

}  // namespace grasp::teaching
