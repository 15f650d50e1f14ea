#include <grasp/config/plugin_config.hpp>
#include <grasp/dataset/io.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <random>

#include <unistd.h>

using namespace grasp;
using namespace grasp::dataset;

namespace {

// Snippet 4.1 of the thesis, verbatim.
const char* const snippet_4_1 = R"(
candidate_0:
  method:
    type: 1
  gripper:
    type: 1
    parameters: [125, 0.085, 0.14, 0.11, 0.14, 3, 70.65, 0.028, 0.0016]
    DOFs: [0.16049]
  parent_frame_id: ""
  position:
    x: -0.00563618
    y: -0.0201342
    z: 0.0118393
  orientation:
    x: -0.683578
    y: 0.685041
    z: -0.180015
    w: 0.176166
)";

const Diagnostic* find(const std::vector<Diagnostic>& diagnostics, Severity severity, const std::string& key) {
    for (const Diagnostic& d : diagnostics) {
        if (d.severity == severity && d.key == key) return &d;
    }
    return nullptr;
}

ReadResult read(const std::string& text) { return read_dataset_text(text, "test.yaml"); }

TEST(DatasetRead, AcceptsTheThesisSnippetVerbatim) {
    const ReadResult result = read(snippet_4_1);
    ASSERT_FALSE(has_errors(result.diagnostics)) << result.diagnostics.front().to_string();
    ASSERT_EQ(result.dataset.candidates.size(), 1u);
    const Candidate& c = result.dataset.candidates[0];
    EXPECT_EQ(c.id, "candidate_0");
    EXPECT_EQ(c.method_type, 1);
    EXPECT_EQ(c.gripper_type, 1);
    EXPECT_EQ(c.gripper_parameters, (std::vector<double>{125, 0.085, 0.14, 0.11, 0.14, 3, 70.65, 0.028, 0.0016}));
    EXPECT_EQ(c.dofs, std::vector<double>{0.16049});
    EXPECT_EQ(c.parent_frame_id, "");
    EXPECT_EQ(c.pose.position, Eigen::Vector3d(-0.00563618, -0.0201342, 0.0118393));
    EXPECT_EQ(c.pose.orientation.x(), -0.683578);  // within the unit tolerance: kept exactly as written
    EXPECT_EQ(c.pose.orientation.w(), 0.176166);
    EXPECT_EQ(c.source.line, 2);
    EXPECT_EQ(c.source.location().file, "test.yaml");
    EXPECT_TRUE(result.diagnostics.empty());
}

TEST(DatasetRead, FlowStyleReadsTheSame) {
    const ReadResult block = read(snippet_4_1);
    const ReadResult flow = read(R"(candidate_0:
  method: {type: 1}
  gripper: {type: 1, parameters: [125, 0.085, 0.14, 0.11, 0.14, 3, 70.65, 0.028, 0.0016], DOFs: [0.16049]}
  parent_frame_id: ""
  position: {x: -0.00563618, y: -0.0201342, z: 0.0118393}
  orientation: {x: -0.683578, y: 0.685041, z: -0.180015, w: 0.176166}
)");
    ASSERT_FALSE(has_errors(flow.diagnostics));
    EXPECT_EQ(format_dataset(flow.dataset), format_dataset(block.dataset));
}

TEST(DatasetRoundTrip, EveryFiniteDoubleSurvivesBitForBit) {
    std::mt19937_64 random(99);
    Dataset dataset;
    for (int i = 0; i < 500; ++i) {
        Candidate c = harness::make_candidate({0, 0, 0});
        c.id = candidate_id(static_cast<std::size_t>(i));
        auto any_finite = [&] {
            for (;;) {
                const uint64_t bits = random();
                double value;
                std::memcpy(&value, &bits, sizeof value);
                if (std::isfinite(value)) return value;
            }
        };
        c.pose.position = {any_finite(), any_finite(), std::ldexp(any_finite(), -1000)};
        c.gripper_parameters = {any_finite(), -0.0, 5e-324, 1.7976931348623157e308, 0.1};
        c.dofs = {any_finite()};
        dataset.candidates.push_back(c);
    }
    const std::string text = format_dataset(dataset);
    const ReadResult back = read(text);
    ASSERT_FALSE(has_errors(back.diagnostics)) << back.diagnostics.front().to_string();
    ASSERT_EQ(back.dataset.candidates.size(), dataset.candidates.size());
    for (std::size_t i = 0; i < dataset.candidates.size(); ++i) {
        const Candidate& a = dataset.candidates[i];
        const Candidate& b = back.dataset.candidates[i];
        for (int k = 0; k < 3; ++k) EXPECT_EQ(std::memcmp(&a.pose.position[k], &b.pose.position[k], sizeof(double)), 0);
        ASSERT_EQ(a.gripper_parameters.size(), b.gripper_parameters.size());
        EXPECT_EQ(std::memcmp(a.gripper_parameters.data(), b.gripper_parameters.data(),
                              a.gripper_parameters.size() * sizeof(double)),
                  0);
        EXPECT_EQ(std::memcmp(a.dofs.data(), b.dofs.data(), sizeof(double)), 0);
    }
    EXPECT_EQ(format_dataset(back.dataset), text);
}

TEST(DatasetRoundTrip, UnknownKeysAreKeptInTheirSections) {
    const ReadResult result = read(R"(candidate_3:
  method: {type: 2, operator: "ana"}
  gripper: {type: 1, parameters: [1, 2, 3, 4, 5, 6], DOFs: [], vendor_code: [7, 8]}
  parent_frame_id: tray
  position: {x: 1, y: 2, z: 3}
  orientation: {x: 0, y: 0, z: 0, w: 1}
  quality: {epsilon: 0.25, volume: 1.5e-05}
  note: keep me
schema_version: 2
)");
    ASSERT_FALSE(has_errors(result.diagnostics));
    EXPECT_NE(find(result.diagnostics, Severity::warning, "candidate_3/quality"), nullptr);
    EXPECT_NE(find(result.diagnostics, Severity::warning, "candidate_3/gripper/vendor_code"), nullptr);
    EXPECT_NE(find(result.diagnostics, Severity::warning, "schema_version"), nullptr);
    const std::string text = format_dataset(result.dataset);
    const ReadResult again = read(text);
    ASSERT_FALSE(has_errors(again.diagnostics)) << text;
    EXPECT_EQ(format_dataset(again.dataset), text);
    EXPECT_NE(text.find("operator: \"ana\""), std::string::npos) << "quoted where it was read\n" << text;
    EXPECT_NE(text.find("vendor_code:"), std::string::npos) << text;
    EXPECT_NE(text.find("epsilon: 0.25"), std::string::npos) << text;
    EXPECT_NE(text.find("volume: 1.5e-05"), std::string::npos) << text;
    EXPECT_NE(text.find("note: keep me"), std::string::npos) << text;
    EXPECT_NE(text.find("schema_version: 2"), std::string::npos) << text;
    EXPECT_EQ(again.dataset.candidates[0].parent_frame_id, "tray");
}

TEST(DatasetRoundTrip, QuotedTextThatLooksLikeANumberOrAWordStaysText) {
    const std::string source = R"(candidate_0:
  method: {type: 2}
  gripper: {type: 1, parameters: [1, 2, 3, 4, 5, 6], DOFs: []}
  position: {x: 0, y: 0, z: 0}
  orientation: {x: 0, y: 0, z: 0, w: 1}
  note: "1.5"
  flag: 'true'
  nothing: "~"
  answer: "yes"
  code: "0x1F"
  name: "ana"
)";
    for (const ReadResult& result : {read(source), read_dataset_text_with_yaml_cpp(source, "q.yaml")}) {
        const std::string text = format_dataset(result.dataset);
        for (const char* kept :
             {"note: \"1.5\"", "flag: \"true\"", "nothing: \"~\"", "answer: \"yes\"", "code: \"0x1F\""}) {
            EXPECT_NE(text.find(kept), std::string::npos) << "a quoted value written plain changes type\n" << text;
        }
        const ReadResult again = read(text);
        ASSERT_FALSE(has_errors(again.diagnostics)) << text;
        for (const ExtraKey& extra : again.dataset.candidates.at(0).extras) {
            EXPECT_EQ(config::yaml_to_json(extra.value, {}).json.type(), nlohmann::json::value_t::string) << extra.key;
        }
        EXPECT_EQ(format_dataset(again.dataset), text);
    }
}

TEST(DatasetErrors, DuplicateCandidatesNameBothLines) {
    const ReadResult result = read(std::string(snippet_4_1) + std::string(snippet_4_1).substr(1));
    const Diagnostic* d = find(result.diagnostics, Severity::error, "candidate_0");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->location.line, 19);
    EXPECT_NE(d->message.find("duplicate key (first defined at line 2)"), std::string::npos);
    EXPECT_EQ(result.dataset.candidates.size(), 1u);
}

TEST(DatasetErrors, DuplicateNestedKeysAreErrors) {
    const ReadResult result = read("candidate_0:\n  method: {type: 1, type: 2}\n");
    EXPECT_NE(find(result.diagnostics, Severity::error, "candidate_0/method/type"), nullptr);
}

TEST(DatasetErrors, NonFiniteNumbersNameFileLineColumnAndKey) {
    const std::string text = std::string(snippet_4_1).replace(std::string(snippet_4_1).find("0.176166"), 8, ".nan");
    const ReadResult result = read(text);
    const Diagnostic* d = find(result.diagnostics, Severity::error, "candidate_0/orientation/w");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->location.line, 18);
    EXPECT_EQ(d->location.column, 8);
    EXPECT_EQ(d->to_string(), "test.yaml:18:8: error: candidate_0/orientation/w: expected a finite number, got .nan");
    const ReadResult infinite = read("candidate_0:\n  position: {x: .inf, y: 0, z: -.Inf}\n");
    EXPECT_NE(find(infinite.diagnostics, Severity::error, "candidate_0/position/x"), nullptr);
    EXPECT_NE(find(infinite.diagnostics, Severity::error, "candidate_0/position/z"), nullptr);
}

TEST(DatasetErrors, WrongTypesAndMissingKeys) {
    const ReadResult result = read(R"(candidate_0:
  method: {type: one}
  gripper: {type: 1, parameters: [1, "2", x]}
  position: {x: 1, y: 2}
  orientation: {x: 0, y: 0, z: 0, w: "1"}
)");
    EXPECT_NE(find(result.diagnostics, Severity::error, "candidate_0/method/type"), nullptr);
    EXPECT_NE(find(result.diagnostics, Severity::error, "candidate_0/gripper/parameters/1"), nullptr);
    EXPECT_NE(find(result.diagnostics, Severity::error, "candidate_0/gripper/parameters/2"), nullptr);
    const Diagnostic* missing = find(result.diagnostics, Severity::error, "candidate_0/position/z");
    ASSERT_NE(missing, nullptr);
    EXPECT_EQ(missing->message, "required key is missing");
    EXPECT_EQ(missing->location.line, 4);
    EXPECT_NE(find(result.diagnostics, Severity::error, "candidate_0/orientation/w"), nullptr);
    const ReadResult empty_candidate = read("candidate_0:\n");
    EXPECT_NE(find(empty_candidate.diagnostics, Severity::error, "candidate_0"), nullptr);
}

TEST(DatasetErrors, ZeroQuaternionIsAnErrorAndANonUnitOneIsNormalised) {
    const ReadResult zero = read(
        "candidate_0:\n  method: {type: 1}\n  gripper: {type: 1}\n  position: {x: 0, y: 0, z: 0}\n"
        "  orientation: {x: 0, y: 0, z: 0, w: 0}\n");
    const Diagnostic* d = find(zero.diagnostics, Severity::error, "candidate_0/orientation");
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d->message.find("zero"), std::string::npos);
    const ReadResult scaled = read(
        "candidate_0:\n  method: {type: 1}\n  gripper: {type: 1}\n  position: {x: 0, y: 0, z: 0}\n"
        "  orientation: {x: 0, y: 0, z: 0, w: 2}\n");
    EXPECT_FALSE(has_errors(scaled.diagnostics));
    EXPECT_NE(find(scaled.diagnostics, Severity::warning, "candidate_0/orientation"), nullptr);
    EXPECT_EQ(scaled.dataset.candidates.at(0).pose.orientation.w(), 1.0);
}

// Squaring 1e200 overflows: a naive norm is infinite and the "normalised" quaternion all zeros, which the writer
// then writes and the reader refuses. Huge or tiny, the direction is a rotation.
TEST(DatasetErrors, AQuaternionOfHugeOrTinyNumbersIsNormalisedNotZeroed) {
    for (const char* scale : {"1e200", "1e-200"}) {
        const ReadResult r = read(std::string("candidate_0:\n  method: {type: 1}\n  gripper: {type: 1}\n"
                                              "  position: {x: 0, y: 0, z: 0}\n  orientation: {x: ") +
                                  scale + ", y: " + scale + ", z: 0, w: 0}\n");
        ASSERT_FALSE(has_errors(r.diagnostics)) << scale;
        const Eigen::Quaterniond& q = r.dataset.candidates.at(0).pose.orientation;
        EXPECT_NEAR(q.x(), std::sqrt(0.5), 1e-15) << scale;
        EXPECT_NEAR(q.y(), std::sqrt(0.5), 1e-15) << scale;
    }
}

// 75,000 nested lists overflowed the fast reader's recursion (SIGSEGV); now both readers stop where it gets too deep.
TEST(DatasetErrors, NestingDeeperThanADatasetIsAnErrorNotACrash) {
    const ReadResult r = read("candidate_0: " + std::string(75000, '[') + std::string(75000, ']') + "\n");
    ASSERT_TRUE(has_errors(r.diagnostics));
    EXPECT_NE(r.diagnostics[0].message.find("nested more than 256 levels"), std::string::npos)
        << r.diagnostics[0].to_string();
    EXPECT_EQ(r.diagnostics[0].location.line, 1);
}

TEST(DatasetErrors, BadIdsSyntaxAndShapes) {
    EXPECT_NE(find(read("candidate_007:\n  method: {type: 1}\n").diagnostics, Severity::error, "candidate_007"),
              nullptr);
    EXPECT_NE(find(read("candidate_-1: {}\n").diagnostics, Severity::error, "candidate_-1"), nullptr);
    const ReadResult syntax = read("candidate_0:\n  method: {type: 1\n  gripper: [\n");
    ASSERT_TRUE(has_errors(syntax.diagnostics));
    EXPECT_GT(syntax.diagnostics[0].location.line, 0);
    EXPECT_NE(syntax.diagnostics[0].message.find("YAML syntax error"), std::string::npos);
    EXPECT_TRUE(has_errors(read("- a\n- b\n").diagnostics));
    EXPECT_FALSE(has_errors(read("").diagnostics));
}

TEST(DatasetFiles, LoadNamesAMissingFileAndWriteIsAtomic) {
    harness::TemporaryFolder folder;
    try {
        load_dataset(folder.path() / "absent.yaml");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("absent.yaml"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
    }
    const ReadResult snippet = read(snippet_4_1);
    write_dataset(folder.path() / "out.yaml", snippet.dataset);
    const Dataset back = load_dataset(folder.path() / "out.yaml");
    EXPECT_EQ(format_dataset(back), format_dataset(snippet.dataset));
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder.path())) ++files;
    EXPECT_EQ(files, 1u) << "no temporary file may be left behind";
}

TEST(DatasetFiles, EmptyFilesFoldersAndUnreadableFilesAreReportedNotCrashed) {
    harness::TemporaryFolder folder;
    std::ofstream(folder.path() / "empty.yaml").close();
    const ReadResult empty = read_dataset_file(folder.path() / "empty.yaml");  // a zero-length file cannot be mapped
    EXPECT_FALSE(has_errors(empty.diagnostics));
    EXPECT_TRUE(empty.dataset.candidates.empty());
    const ReadResult folder_read = read_dataset_file(folder.path());
    ASSERT_TRUE(has_errors(folder_read.diagnostics));
    EXPECT_EQ(folder_read.diagnostics[0].message, "a folder, not a file");
    std::ofstream(folder.path() / "locked.yaml") << snippet_4_1;
    std::filesystem::permissions(folder.path() / "locked.yaml", std::filesystem::perms::none);
    if (::geteuid() != 0) {  // root reads anything
        const ReadResult locked = read_dataset_file(folder.path() / "locked.yaml");
        ASSERT_TRUE(has_errors(locked.diagnostics));
        EXPECT_NE(locked.diagnostics[0].message.find("cannot read"), std::string::npos);
    }
}

TEST(DatasetFiles, CandidatesShareTheirFilesPath) {
    harness::TemporaryFolder folder;
    std::ofstream(folder.path() / "two.yaml") << snippet_4_1 << std::string(snippet_4_1).replace(1, 11, "candidate_1");
    const Dataset two = load_dataset(folder.path() / "two.yaml");
    ASSERT_EQ(two.candidates.size(), 2u);
    EXPECT_EQ(two.candidates[0].source.file, two.candidates[1].source.file) << "one path object per file";
    EXPECT_EQ(two.candidates[1].source.location().file, folder.path() / "two.yaml");
    EXPECT_EQ(two.candidates[1].source.line, 20);  // the second copy starts with a blank line
}

}  // namespace

namespace {

std::string describe(const ReadResult& r) {
    std::string text = format_dataset(r.dataset);
    for (const Diagnostic& d : r.diagnostics) text += "\n" + d.to_string();
    return text;
}

// The fast parser and yaml-cpp must agree on every value, key, unknown key and message.
TEST(DatasetFastPath, AgreesWithYamlCpp) {
    const std::vector<std::string> documents{
        snippet_4_1,
        "# a comment\n---\ncandidate_0:  # trailing comment\n  method: {type: 1}\n  gripper: {type: 1, parameters: "
        "[1,2 , 3], DOFs: []}\n"
        "  parent_frame_id: 'o''brien'\n  position: {x: +1.5e-3, y: -0, z: .5}\n"
        "  orientation:\n    x: 0\n    y: 0\n    z: 0\n    w: 1\n\n  note: \"tab\\there \\\"q\\\"\"\n",
        "candidate_0:\r\n  method: {type: 1}\r\n  gripper: {type: 1, parameters: [\r\n      1, 2]}\r\n"
        "  position: {x: 1, y: 2, z: 3}\r\n  orientation: {x: 0, y: 0, z: 0, w: 1}\r\n",
        "candidate_0:\n  method: {type: 1}\n  gripper: {type: 1, parameters: [1, .nan]}\n  position: {x: 1, y: 2}\n"
        "  orientation: {x: 0, y: 0, z: 0, w: 0}\ncandidate_0: {}\nextra_top: {a: [1, {b: c}]}\ncandidate_07: {}\n",
        "candidate_1:\n  method:\n    type: 2\n    type: 3\n  gripper:\n  position: [1, 2, 3]\n  orientation: {x: '0', "
        "y: 0, z: 0, w: 1}\n"
        "  meta:\n    operator: ana\n    shift:\n      day: 2\n",
        "",
        "# only a comment\n",
        // Found by fuzz_dataset: YAML's indicators cannot start a plain key or value, which the fast reader once took.
        "a: 1\n, z: 1\n",
        "] z: 1\n",
        "candidate_0:\n  ,x: 1\n",
        "a: ,b\n",
        "a: {k: ,b}\n",
        "a: [1, @b]\n",
        "a: -1\nb: x,y\n",
        "a: b\r",
        // Found by fuzz_dataset in CI: a tab before the colon, which YAML strips from a plain key as it strips a space.
        "0\b?\b?\b\t:",
        "a\t: 1\nb: 2 \t# c\nc: x\ty\n",
    };
    for (const std::string& text : documents) {
        EXPECT_EQ(describe(read_dataset_text(text, "f.yaml")),
                  describe(read_dataset_text_with_yaml_cpp(text, "f.yaml")))
            << text;
    }
}

// Found by fuzz_dataset: yaml-cpp's emitter wrote a carriage return raw in a plain scalar, and read back it ended the
// line. What `format` writes reads back as the same dataset, shared nodes staying shared.
TEST(DatasetFormat, ACarriageReturnInAnExtraSurvivesARoundTrip) {
    const ReadResult read =
        read_dataset_text("note: \"x\\ry\"\nshared: {a: &s [\"1\\r\", 2], b: *s, c: *s}\n\"k\\r\": 1\n", "f.yaml");
    ASSERT_FALSE(has_errors(read.diagnostics)) << describe(read);
    ASSERT_EQ(read.dataset.extras.size(), 3u);
    const std::string written = format_dataset(read.dataset);
    EXPECT_EQ(written.find("\r"), std::string::npos) << "no raw carriage return in: " << written;
    EXPECT_NE(written.find("note: \"x\\ry\""), std::string::npos) << written;
    EXPECT_EQ(std::count(written.begin(), written.end(), '*'), 2) << "two aliases, not three copies: " << written;
    const ReadResult again = read_dataset_text(written, "written.yaml");
    ASSERT_FALSE(has_errors(again.diagnostics)) << describe(again);
    EXPECT_EQ(format_dataset(again.dataset), written);
    EXPECT_EQ(again.dataset.extras[1].second["c"][0].Scalar(), "1\r");
    EXPECT_EQ(again.dataset.extras[2].first, "k\r");
}

// Found by fuzz_dataset: bytes that are not UTF-8 were written back as U+FFFD, so `format` did not reproduce what it
// read. YAML is Unicode: such a file is refused at its first bad byte, by both readers; UTF-8 is kept as written.
// Also found by fuzz_dataset: a NUL, and a carriage return without a line feed (a line end for YAML and the fast
// reader, not for yaml-cpp), made the readers disagree. Both refuse them where they are.
TEST(DatasetRead, ANulOrALoneCarriageReturnIsRefusedWhereItIs) {
    for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
             {std::string("a: 1\nb\0: 2\n", 12), "f.yaml:2:2: error: a NUL byte: this is not a text file"},
             {" \r#.x: 1\n",
              "f.yaml:1:2: error: a carriage return without a line feed (save the file with LF or CRLF line ends)"},
             {"a: 1\r\nb: 2\r",
              "f.yaml:2:5: error: a carriage return without a line feed (save the file with LF "
              "or CRLF line ends)"}}) {
        for (const ReadResult& read :
             {read_dataset_text(text, "f.yaml"), read_dataset_text_with_yaml_cpp(text, "f.yaml")}) {
            ASSERT_TRUE(has_errors(read.diagnostics)) << text;
            EXPECT_EQ(read.diagnostics.front().to_string(), expected);
        }
    }
    EXPECT_FALSE(has_errors(read_dataset_text("a: 1\r\nb: 2\r\n", "f.yaml").diagnostics)) << "CRLF is fine";
}

TEST(DatasetRead, TextThatIsNotUtf8IsRefusedWhereItStarts) {
    const std::string latin1 = "note: ok\nop\xe9rateur: ana\n";
    for (const ReadResult& read :
         {read_dataset_text(latin1, "f.yaml"), read_dataset_text_with_yaml_cpp(latin1, "f.yaml")}) {
        ASSERT_TRUE(has_errors(read.diagnostics));
        EXPECT_EQ(read.diagnostics.front().to_string(),
                  "f.yaml:2:3: error: not valid UTF-8 text (save the file as UTF-8)");
    }
    const ReadResult utf8 = read_dataset_text("op\xc3\xa9rateur: \xe2\x82\xac\n", "f.yaml");
    ASSERT_FALSE(has_errors(utf8.diagnostics)) << describe(utf8);
    const std::string written = format_dataset(utf8.dataset);
    EXPECT_EQ(written, "op\xc3\xa9rateur: \xe2\x82\xac\n");
    EXPECT_EQ(format_dataset(read_dataset_text(written, "w.yaml").dataset), written);
}

// Found by fuzz_dataset: a key of 350 control bytes was written as an implicit key of 1400 characters ("\x1c" each),
// past YAML's 1024, and the written file could not be read. Such keys are written in the explicit form, top level and
// nested, and read back as they were.
TEST(DatasetFormat, AKeyLongOnceEscapedIsWrittenSoItReadsBack) {
    const std::string control(350, '\x1c');
    dataset::Dataset data;
    data.extras.emplace_back(control, YAML::Node(0));
    YAML::Node nested(YAML::NodeType::Map);
    nested[control] = 1;
    data.extras.emplace_back("nested", nested);
    const std::string written = format_dataset(data);
    const ReadResult again = read_dataset_text(written, "written.yaml");
    ASSERT_FALSE(has_errors(again.diagnostics)) << describe(again);
    ASSERT_EQ(again.dataset.extras.size(), 2u);
    EXPECT_EQ(again.dataset.extras[0].first, control);
    EXPECT_EQ(again.dataset.extras[1].second[control].as<int>(), 1);
    EXPECT_EQ(format_dataset(again.dataset), written);
}

// Found by fuzz_dataset: an extra was written by yaml-cpp's emitter unless it held something that emitter gets wrong,
// and then by this project's writer, which named anchors otherwise and dropped the tags of maps and lists. A key
// written quoted the first time made the second `format` take the other writer, so `format` was not stable. One writer
// writes every extra, with yaml-cpp's anchor names and every tag.
TEST(DatasetFormat, AnExtraIsWrittenTheSameWayWhateverItHolds) {
    for (const std::string& text : {std::string("&a\n\x1a: *a\n"), std::string("x: !foo {a: 1}\ny: !foo {a: \"1\"}\n"),
                                    std::string("k: &s [1, \"2\"]\nl: *s\nm: !bar [\"\\r\"]\n")}) {
        const ReadResult read = read_dataset_text(text, "f.yaml");
        ASSERT_FALSE(has_errors(read.diagnostics)) << describe(read);
        const std::string written = format_dataset(read.dataset);
        const ReadResult again = read_dataset_text(written, "written.yaml");
        ASSERT_FALSE(has_errors(again.diagnostics)) << describe(again);
        EXPECT_EQ(format_dataset(again.dataset), written) << "from: " << text;
    }
    const std::string tagged = format_dataset(read_dataset_text("y: !foo {a: \"1\"}\n", "f.yaml").dataset);
    EXPECT_NE(tagged.find("!foo"), std::string::npos) << tagged;
}

// Found by fuzz_dataset: a long plain key holding 388 '[' was read, then written in the explicit form, which goes to
// yaml-cpp, whose nesting guard counts brackets even inside plain text: `format` wrote a file it could not read.
TEST(DatasetFormat, TextWithManyBracketsIsWrittenSoThatItReadsBack) {
    const std::string found = "candidat_:0e " + std::string(388, '[') + std::string(25, ']') + ", z: 0.0141885" +
                              std::string(268, ']') + "\n";
    const ReadResult read = read_dataset_text(found, "f.yaml");
    ASSERT_FALSE(has_errors(read.diagnostics)) << describe(read);
    const std::string written = format_dataset(read.dataset);
    const ReadResult again = read_dataset_text(written, "written.yaml");
    ASSERT_FALSE(has_errors(again.diagnostics)) << describe(again);
    EXPECT_EQ(format_dataset(again.dataset), written);
}

// What the fast parser does not take, yaml-cpp reads, with its meaning.
TEST(DatasetFastPath, HandsTheRestOfYamlToYamlCpp) {
    const ReadResult anchors = read_dataset_text(
        "candidate_0: &grasp\n  method: {type: 1}\n  gripper: {type: 1, parameters: [1], DOFs: []}\n"
        "  position: {x: 1, y: 2, z: 3}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\ncandidate_1: *grasp\n",
        "f.yaml");
    ASSERT_FALSE(has_errors(anchors.diagnostics));
    EXPECT_EQ(anchors.dataset.candidates.size(), 2u);
    const ReadResult block_list = read_dataset_text(
        "candidate_0:\n  method: {type: 1}\n  gripper:\n    type: 1\n    parameters:\n      - 125\n      - 0.5\n"
        "  position: {x: 1, y: 2, z: 3}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n  note: |\n    two\n    lines\n",
        "f.yaml");
    ASSERT_FALSE(has_errors(block_list.diagnostics));
    EXPECT_EQ(block_list.dataset.candidates.at(0).gripper_parameters, (std::vector<double>{125, 0.5}));
    // Found by fuzz_dataset: a NUL byte in the text once looped the fast reader forever, growing memory.
    const std::string with_nul("candidate_0:\0\0 &a\n  method: {type: 5}\ncandidate_2: {}\n", 54);
    EXPECT_TRUE(has_errors(read_dataset_text(with_nul, "f.yaml").diagnostics));
    const ReadResult broken = read_dataset_text("candidate_0:\n  method: {type: 1\n", "f.yaml");
    ASSERT_TRUE(has_errors(broken.diagnostics));
    EXPECT_NE(broken.diagnostics[0].message.find("YAML syntax error"), std::string::npos);
}

}  // namespace
