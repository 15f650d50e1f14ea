// The stereo tracker protocol (docs/protocol/stereo-tracker.md): newline-delimited JSON over TCP. The messages as
// structs, and their one encoding and decoding, shared by the stereo_tracker_tcp plugin (the client) and tracker-sim
// (a server).
#pragma once

#include "grasp/geometry/pose.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::tracker {

constexpr int protocol_version = 1;
constexpr std::size_t max_line_bytes = 1 << 20;  // a reply of a 10 s window at 250 Hz fits

struct ProtocolError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Hello {
    int protocol = protocol_version;
    std::string server;
    double heartbeat_s = 0.2;
    double rate_hz = 60.0;
    std::vector<std::string> markers;
};

struct Heartbeat {
    double time_s = 0.0;
};

struct PoseRequest {
    uint64_t id = 0;
    std::string marker;
    double window_s = 0.0;  // 0: the latest sample
};

struct Sample {
    double time_s = 0.0;
    geometry::Pose pose;
    double quality = 1.0;
};

struct PoseReply {
    uint64_t id = 0;
    std::string marker;
    std::vector<Sample> samples;
};

struct ErrorReply {
    uint64_t id = 0;
    std::string code;  // "unknown_marker", "not_visible", "bad_request"
    std::string message;
};

// One line (without its newline) as JSON text.
std::string encode(const Hello& m);
std::string encode(const Heartbeat& m);
std::string encode(const PoseRequest& m);
std::string encode(const PoseReply& m);
std::string encode(const ErrorReply& m);

// Parses a line; throws ProtocolError naming the field that is missing or wrong.
nlohmann::json parse_line(const std::string& line);
std::string type_of(const nlohmann::json& message);
Hello decode_hello(const nlohmann::json& message);
Heartbeat decode_heartbeat(const nlohmann::json& message);
PoseRequest decode_pose_request(const nlohmann::json& message);
PoseReply decode_pose_reply(const nlohmann::json& message);
ErrorReply decode_error(const nlohmann::json& message);

// Reads the position [x, y, z] and orientation [x, y, z, w] of a sample or of the simulator's controls (written by
// geometry::pose_to_json); throws ProtocolError naming `where`.
geometry::Pose decode_pose(const nlohmann::json& message, const std::string& where);

}  // namespace grasp::tracker
