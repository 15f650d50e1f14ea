#include <grasp/daemon/request_codec.hpp>

#include <grasp/geometry/pose_json.hpp>
#include <grasp/util/diagnostic.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace grasp::daemon {

using nlohmann::json;

namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& problem) {
    throw InputError({{Severity::error, {}, field, problem}});
}

// An unsigned integer member in [0, maximum].
unsigned small_number(const json& body, const char* key, unsigned maximum) {
    static const json absent;
    const auto found = body.find(key);  // a reference, never a copy (a deep member cost the stack)
    const json& value = found != body.end() ? *found : absent;
    if (!value.is_number_integer() || value.get<long long>() < 0 || value.get<long long>() > maximum) {
        refuse(key, "expected an integer in 0.." + std::to_string(maximum));
    }
    return value.get<unsigned>();
}

std::string required_string(const json& body, const std::string& object_key, const char* field) {
    const std::string key = object_key.empty() ? field : object_key + "/" + field;
    const auto it = body.find(field);
    if (it == body.end() || !it->is_string() || it->get<std::string>().empty()) {
        refuse(key, "a non-empty string is required");
    }
    return it->get<std::string>();
}

geometry::Pose required_pose(const json& body, const std::string& key, const char* field) {
    const auto it = body.find(field);
    if (it == body.end()) refuse(key, "required");
    try {
        return geometry::pose_from_json(*it, key);
    } catch (const geometry::PoseError& e) {
        refuse(e.key(), e.problem());
    }
}

std::vector<selection::NamedFrame> frames_of(const json& frames) {
    if (!frames.is_array()) refuse("frames", "expected a list");
    std::vector<selection::NamedFrame> out;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const json& frame = frames[i];
        const std::string key = "frames/" + std::to_string(i);
        if (!frame.is_object()) refuse(key, "expected {name, parent, pose}");
        selection::NamedFrame named;
        named.name = required_string(frame, key, "name");
        // A tree of frames has one frame per name: a second one would be silently shadowed by the first.
        if (std::any_of(out.begin(), out.end(), [&](const selection::NamedFrame& f) { return f.name == named.name; })) {
            refuse(key + "/name", "a second frame named '" + named.name + "'");
        }
        const auto parent = frame.find("parent");
        if (parent != frame.end() && !parent->is_string()) refuse(key + "/parent", "expected a frame's name");
        named.parent = parent != frame.end() ? parent->get<std::string>() : "";
        named.pose = required_pose(frame, key + "/pose", "pose");
        out.push_back(std::move(named));
    }
    return out;
}

}  // namespace

void require_known_members(const json& body, const std::vector<std::string_view>& known) {
    if (!body.is_object()) refuse("", "expected a JSON object");
    for (const auto& member : body.items()) {
        const std::string& key = member.key();
        if (std::find(known.begin(), known.end(), key) != known.end()) continue;
        std::string names;
        for (std::string_view name : known) names += (names.empty() ? "" : ", ") + std::string(name);
        refuse(key, "unknown member (known: " + names + ")");
    }
}

SelectRequest decode_select_request(const json& body, const std::vector<std::string>& cascades) {
    if (!body.is_object()) refuse("", "the body must be a JSON object (docs/api.md)");
    SelectRequest decoded;
    if (body.contains("cascade")) {
        decoded.cascade = required_string(body, "", "cascade");
    } else if (cascades.size() == 1) {
        decoded.cascade = cascades.front();
    }
    if (std::find(cascades.begin(), cascades.end(), decoded.cascade) == cascades.end()) {
        refuse("cascade", "no cascade named '" + decoded.cascade + "' (selection/cascades)");
    }
    if (body.contains("dataset")) {
        decoded.dataset = required_string(body, "", "dataset");
    } else if (body.contains("dataset_file")) {
        decoded.dataset_file = required_string(body, "", "dataset_file");
    } else {
        refuse("dataset", "name a pre-loaded 'dataset' or a 'dataset_file'");
    }
    selection::Request& request = decoded.request;
    request.object_in_world = required_pose(body, "object_pose", "object_pose");
    if (body.contains("tcp_pose")) request.tcp_in_world = required_pose(body, "tcp_pose", "tcp_pose");
    if (body.contains("frames")) request.frames = frames_of(body["frames"]);
    if (body.contains("top_k")) {
        const json& top_k = body["top_k"];
        if (!top_k.is_number_unsigned() || top_k.get<std::size_t>() == 0) refuse("top_k", "a positive integer");
        request.top_k = top_k.get<std::size_t>();
    }
    if (body.contains("all")) {
        if (!body["all"].is_boolean()) refuse("all", "true or false");
        request.evaluate_all = body["all"].get<bool>();
    }
    return decoded;
}

DatasetRequest decode_dataset_request(const json& body) {
    if (!body.is_object()) refuse("", "the body must be a JSON object (docs/api.md)");
    return {required_string(body, "", "name"), required_string(body, "", "file")};
}

ToolTestRequest decode_tool_test_request(const json& body) {
    require_known_members(body, {"led", "relays"});
    ToolTestRequest decoded;
    decoded.led = static_cast<uint8_t>(small_number(body, "led", 7));
    decoded.relays = static_cast<uint8_t>(small_number(body, "relays", 3));
    return decoded;
}

handler_protocol::Configuration decode_tool_configuration(const json& body) {
    const auto& names = handler_protocol::configuration_field_names;
    require_known_members(body, {std::begin(names), std::end(names)});
    handler_protocol::Configuration timings;
    for (std::size_t i = 0; i < std::size(names); ++i) {
        const handler_protocol::ConfigurationField& f = handler_protocol::configuration_fields[i];
        if (!body.contains(names[i])) continue;
        const unsigned value = small_number(body, names[i], f.max_ms);
        if (value != 0 && value < f.min_ms) {
            refuse(names[i], "expected 0 (keep) or " + std::to_string(f.min_ms) + ".." + std::to_string(f.max_ms) +
                                 " (docs/protocol/handler-tool.md §6)");
        }
        timings.*(f.field) = static_cast<uint16_t>(value);
    }
    return timings;
}

ManualGraspRequest decode_manual_grasp_request(const json& body) {
    require_known_members(body, {"pose", "dofs"});
    if (!body.contains("pose")) refuse("pose", "missing: the candidate's pose in the object");
    ManualGraspRequest decoded;
    decoded.pose = required_pose(body, "pose", "pose");
    if (!(decoded.pose.position.norm() <= max_manual_reach_m)) {
        refuse("pose/position", "a grasp placed by hand lies within " + std::to_string(int(max_manual_reach_m)) +
                                    " m of the object's frame");
    }
    if (body.contains("dofs")) {
        const json& given = body["dofs"];
        if (!given.is_array()) refuse("dofs", "expected a list of numbers");
        decoded.dofs.emplace();
        for (const json& value : given) {
            if (!value.is_number() || !std::isfinite(value.get<double>())) refuse("dofs", "expected finite numbers");
            decoded.dofs->push_back(value.get<double>());
        }
    }
    return decoded;
}

}  // namespace grasp::daemon
