#include <grasp/tracker/tracker_protocol.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

namespace {

using namespace grasp::tracker;

std::string refusal(const std::function<void()>& decode) {
    try {
        decode();
    } catch (const ProtocolError& e) {
        return e.what();
    }
    return "accepted";
}

// The document is the oracle, not this codec: the example lines of docs/protocol/stereo-tracker.md, read from the
// page itself, decode to the values written there, and what the codec writes of each is the same JSON. A codec that
// drifted from the page on both ends (tracker-sim and the plugin share it) fails here.
TEST(TrackerProtocol, TheDocumentsExampleLinesDecodeAndEncodeAsWritten) {
    std::ifstream page(grasp::harness::source_dir() / "docs" / "protocol" / "stereo-tracker.md");
    std::vector<std::string> lines;
    for (std::string line; std::getline(page, line);) {
        if (line.rfind("S: {", 0) == 0 || line.rfind("C: {", 0) == 0) lines.push_back(line.substr(3));
    }
    ASSERT_EQ(lines.size(), 7u) << "the example section changed: update this test with it";
    std::vector<std::string> types;
    for (const std::string& line : lines) {
        const nlohmann::json m = parse_line(line);
        const std::string type = type_of(m);
        types.push_back(type);
        std::string encoded;
        if (type == "hello") {
            encoded = encode(decode_hello(m));
        } else if (type == "heartbeat") {
            encoded = encode(decode_heartbeat(m));
        } else if (type == "pose_request") {
            encoded = encode(decode_pose_request(m));
        } else if (type == "pose_reply") {
            encoded = encode(decode_pose_reply(m));
        } else {
            encoded = encode(decode_error(m));
        }
        EXPECT_EQ(nlohmann::json::parse(encoded), m) << line << "\nwritten back as\n" << encoded;
    }
    EXPECT_EQ(types, (std::vector<std::string>{"hello", "pose_request", "heartbeat", "pose_reply", "pose_request",
                                               "error", "heartbeat"}));
    // The values, as the page writes them.
    const Hello hello = decode_hello(parse_line(lines[0]));
    EXPECT_EQ(hello.protocol, 1);
    EXPECT_EQ(hello.server, "tracker-sim 1.0");
    EXPECT_EQ(hello.heartbeat_s, 0.2);
    EXPECT_EQ(hello.rate_hz, 60.0);
    EXPECT_EQ(hello.markers, std::vector<std::string>{"tool"});
    const PoseRequest request = decode_pose_request(parse_line(lines[1]));
    EXPECT_EQ(request.id, 1u);
    EXPECT_EQ(request.marker, "tool");
    EXPECT_EQ(request.window_s, 3.0);
    EXPECT_EQ(decode_heartbeat(parse_line(lines[2])).time_s, 5021.2);
    const PoseReply reply = decode_pose_reply(parse_line(lines[3]));
    EXPECT_EQ(reply.id, 1u);
    ASSERT_EQ(reply.samples.size(), 2u);
    EXPECT_EQ(reply.samples[0].time_s, 5018.21);
    EXPECT_EQ(reply.samples[1].time_s, 5018.23);
    EXPECT_EQ(reply.samples[0].pose.position, Eigen::Vector3d(0.4, 0.1, 0.3));
    EXPECT_EQ(reply.samples[0].pose.orientation.z(), 0.7071067811865476) << "[x, y, z, w] order";
    EXPECT_EQ(reply.samples[0].pose.orientation.w(), 0.7071067811865476);
    EXPECT_EQ(reply.samples[0].quality, 0.97);
    const ErrorReply error = decode_error(parse_line(lines[5]));
    EXPECT_EQ(error.id, 2u);
    EXPECT_EQ(error.code, "unknown_marker");
    EXPECT_EQ(error.message, "no marker named 'elbow'");
}

TEST(TrackerProtocol, EveryMessageRoundTripsThroughItsOneLine) {
    Hello hello;
    hello.server = "tracker-sim 1.0";
    hello.markers = {"tool", "wand"};
    const auto hello_back = decode_hello(parse_line(encode(hello)));
    EXPECT_EQ(type_of(parse_line(encode(hello))), "hello");
    EXPECT_EQ(hello_back.server, "tracker-sim 1.0");
    EXPECT_EQ(hello_back.markers, hello.markers);
    EXPECT_EQ(hello_back.protocol, protocol_version);

    EXPECT_EQ(decode_heartbeat(parse_line(encode(Heartbeat{12.5}))).time_s, 12.5);

    const auto request = decode_pose_request(parse_line(encode(PoseRequest{7, "tool", 3.0})));
    EXPECT_EQ(request.id, 7U);
    EXPECT_EQ(request.marker, "tool");
    EXPECT_EQ(request.window_s, 3.0);

    PoseReply reply{7, "tool", {}};
    reply.samples.push_back({1.0, {{0.1, 0.2, 0.3}, Eigen::Quaterniond(0, 1, 0, 0)}, 0.9});
    const auto reply_back = decode_pose_reply(parse_line(encode(reply)));
    ASSERT_EQ(reply_back.samples.size(), 1U);
    EXPECT_TRUE(reply_back.samples[0].pose.position.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
    EXPECT_EQ(reply_back.samples[0].pose.orientation.x(), 1.0);
    EXPECT_EQ(reply_back.samples[0].quality, 0.9);

    const auto error = decode_error(parse_line(encode(ErrorReply{7, "not_visible", "the marker is hidden"})));
    EXPECT_EQ(error.code, "not_visible");
    EXPECT_EQ(error.message, "the marker is hidden");
}

// Found by fuzz_tracker_protocol: a pose read, written and read again moved its last bits, because a unit
// quaternion was divided by its norm once more. And a huge one no longer overflows into zeros.
TEST(TrackerProtocol, AReadPoseWrittenAndReadAgainIsTheSameBitForBit) {
    const std::string line =
        R"({"type":"pose_reply","id":1,"marker":"tool","samples":[{"time_s":5018.21,"position":[4.0,0.1,0.3],)"
        R"("orientation":[5,0,0.7070,0.7071],"quality":0.97}]},)";
    const std::string once = encode(decode_pose_reply(parse_line(line.substr(0, line.size() - 1))));
    EXPECT_EQ(encode(decode_pose_reply(parse_line(once))), once);
    const auto huge =
        decode_pose(nlohmann::json::parse(R"({"position":[0,0,0],"orientation":[1e200,1e200,0,0]})"), "sample");
    EXPECT_NEAR(huge.orientation.x(), std::sqrt(0.5), 1e-15);
}

TEST(TrackerProtocol, ABadMessageIsRefusedNamingTheMessageAndTheField) {
    EXPECT_EQ(
        refusal([] { decode_pose_request(parse_line(R"({"type":"pose_request","marker":"tool","window_s":1})")); }),
        "pose_request: missing 'id'");
    EXPECT_EQ(refusal([] {
                  decode_pose_request(parse_line(R"({"type":"pose_request","id":-1,"marker":"tool","window_s":1})"));
              }),
              "pose_request: 'id' must be an unsigned integer");
    EXPECT_EQ(refusal([] {
                  decode_pose_request(parse_line(R"({"type":"pose_request","id":1,"marker":"tool","window_s":61})"));
              }),
              "pose_request: 'window_s' must be in [0, 60]");
    for (const char* protocol : {"1e70", "-1", "1.5", "\"1\"", "18446744073709551615"}) {
        EXPECT_EQ(refusal([&] {
                      decode_hello(parse_line(std::string(R"({"type":"hello","protocol":)") + protocol +
                                              R"(,"heartbeat_s":0.2})"));
                  }),
                  "hello: 'protocol' must be a whole number from 0 to 1000000")
            << protocol;  // found by fuzz_tracker_protocol: 1e70 was cast to int
    }
    EXPECT_NE(refusal([] { parse_line("{not json"); }), "accepted");
    EXPECT_NE(
        refusal([] { decode_pose(nlohmann::json::parse(R"({"position":[0,0,0],"orientation":[0,0,0,0]})"), "s"); }),
        "accepted")
        << "a zero quaternion";
    EXPECT_NE(refusal([] { decode_pose(nlohmann::json::parse(R"({"position":[0,0],"orientation":[0,0,0,1]})"), "s"); }),
              "accepted");
}

}  // namespace
