#include "grasp/tracker/tracker_protocol.hpp"
#include <grasp/util/json_text.hpp>

#include "grasp/geometry/pose_json.hpp"

#include <cmath>

namespace grasp::tracker {

using nlohmann::json;

namespace {

const json& field(const json& m, const char* key, const std::string& where) {
    const auto it = m.find(key);
    if (it == m.end()) throw ProtocolError(where + ": missing '" + key + "'");
    return *it;
}

double number(const json& m, const char* key, const std::string& where) {
    const json& v = field(m, key, where);
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
        throw ProtocolError(where + ": '" + key + "' must be a finite number");
    }
    return v.get<double>();
}

// Found by fuzz_tracker_protocol: a protocol of 1e70 was cast to int (undefined behaviour).
int version_number(const json& m, const char* key, const std::string& where) {
    const json& v = field(m, key, where);
    const bool fits = v.is_number_unsigned()
                          ? v.get<uint64_t>() <= 1000000
                          : v.is_number_integer() && v.get<int64_t>() >= 0 && v.get<int64_t>() <= 1000000;
    if (!fits) throw ProtocolError(where + ": '" + key + "' must be a whole number from 0 to 1000000");
    return static_cast<int>(v.get<int64_t>());
}

uint64_t id_of(const json& m, const std::string& where) {
    const json& v = field(m, "id", where);
    if (!v.is_number_unsigned()) throw ProtocolError(where + ": 'id' must be an unsigned integer");
    return v.get<uint64_t>();
}

std::string text(const json& m, const char* key, const std::string& where) {
    const json& v = field(m, key, where);
    if (!v.is_string()) throw ProtocolError(where + ": '" + key + "' must be a string");
    return v.get<std::string>();
}

std::vector<double> numbers(const json& m, const char* key, std::size_t count, const std::string& where) {
    const json& v = field(m, key, where);
    if (!v.is_array() || v.size() != count) {
        throw ProtocolError(where + ": '" + key + "' must be an array of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (const json& x : v) {
        if (!x.is_number() || !std::isfinite(x.get<double>())) {
            throw ProtocolError(where + ": '" + key + "' must hold finite numbers");
        }
        out.push_back(x.get<double>());
    }
    return out;
}

}  // namespace

geometry::Pose decode_pose(const json& m, const std::string& where) {
    const auto p = numbers(m, "position", 3, where);
    const auto q = numbers(m, "orientation", 4, where);
    const auto orientation = geometry::unit_quaternion(Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
    if (!orientation) throw ProtocolError(where + ": 'orientation' is a zero quaternion");
    return {{p[0], p[1], p[2]}, *orientation};
}

std::string encode(const Hello& m) {
    return json{{"type", "hello"},      {"protocol", m.protocol}, {"server", m.server}, {"heartbeat_s", m.heartbeat_s},
                {"rate_hz", m.rate_hz}, {"markers", m.markers}}
        .dump();
}

std::string encode(const Heartbeat& m) { return json{{"type", "heartbeat"}, {"time_s", m.time_s}}.dump(); }

std::string encode(const PoseRequest& m) {
    return json{{"type", "pose_request"}, {"id", m.id}, {"marker", m.marker}, {"window_s", m.window_s}}.dump();
}

std::string encode(const PoseReply& m) {
    json samples = json::array();
    for (const Sample& s : m.samples) {
        json sample = geometry::pose_to_json(s.pose);
        sample["time_s"] = s.time_s;
        sample["quality"] = s.quality;
        samples.push_back(std::move(sample));
    }
    return json{{"type", "pose_reply"}, {"id", m.id}, {"marker", m.marker}, {"samples", std::move(samples)}}.dump();
}

std::string encode(const ErrorReply& m) {
    return json{{"type", "error"}, {"id", m.id}, {"code", m.code}, {"message", m.message}}.dump();
}

json parse_line(const std::string& line) {
    std::optional<json> m = parse_json(line);
    if (!m || !m->is_object()) throw ProtocolError("not a JSON object: " + line.substr(0, 80));
    return std::move(*m);
}

std::string type_of(const json& m) { return text(m, "type", "message"); }

Hello decode_hello(const json& m) {
    Hello h;
    h.protocol = version_number(m, "protocol", "hello");
    h.server = m.contains("server") ? text(m, "server", "hello") : "";
    h.heartbeat_s = number(m, "heartbeat_s", "hello");
    h.rate_hz = m.contains("rate_hz") ? number(m, "rate_hz", "hello") : 0.0;
    if (m.contains("markers") && m["markers"].is_array()) {
        for (const json& x : m["markers"]) {
            if (x.is_string()) h.markers.push_back(x.get<std::string>());
        }
    }
    return h;
}

Heartbeat decode_heartbeat(const json& m) { return {m.contains("time_s") ? number(m, "time_s", "heartbeat") : 0.0}; }

PoseRequest decode_pose_request(const json& m) {
    PoseRequest r;
    r.id = id_of(m, "pose_request");
    r.marker = text(m, "marker", "pose_request");
    r.window_s = number(m, "window_s", "pose_request");
    if (r.window_s < 0 || r.window_s > 60) throw ProtocolError("pose_request: 'window_s' must be in [0, 60]");
    return r;
}

PoseReply decode_pose_reply(const json& m) {
    PoseReply r;
    r.id = id_of(m, "pose_reply");
    r.marker = text(m, "marker", "pose_reply");
    const json& samples = field(m, "samples", "pose_reply");
    if (!samples.is_array()) throw ProtocolError("pose_reply: 'samples' must be an array");
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const std::string where = "pose_reply sample " + std::to_string(i);
        if (!samples[i].is_object()) throw ProtocolError(where + ": not an object");
        Sample s;
        s.pose = decode_pose(samples[i], where);
        s.time_s = number(samples[i], "time_s", where);
        s.quality = number(samples[i], "quality", where);
        r.samples.push_back(s);
    }
    return r;
}

ErrorReply decode_error(const json& m) {
    return {m.contains("id") ? id_of(m, "error") : 0, text(m, "code", "error"),
            m.contains("message") ? text(m, "message", "error") : ""};
}

}  // namespace grasp::tracker
