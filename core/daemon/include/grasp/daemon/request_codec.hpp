// The API's request bodies (docs/api.md) decoded apart from the daemon, so that every field's handling is
// unit-tested: POST /select, POST /datasets, POST /tool/test, POST /tool/configure and POST /grasps/manual. Poses are
// read by geometry::pose_from_json, the one pose reader. Every refusal is an InputError naming the request's field.
#pragma once

#include <grasp/geometry/pose.hpp>
#include <grasp/selection/selector.hpp>

#include "handler_protocol.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace grasp::daemon {

// Every body that names its members refuses the others: a misspelt member ("hold_m") would otherwise be ignored and
// the request answered as if it had done what was asked. Throws InputError at the first unknown member, listing the
// known ones, or when the body is not an object.
void require_known_members(const nlohmann::json& body, const std::vector<std::string_view>& known);

struct SelectRequest {
    std::string cascade;         // one of the daemon's cascades: the one named, or its only one when none is
    std::string dataset;         // a pre-loaded dataset's name, or
    std::string dataset_file;    // a dataset file read for this request; `dataset` wins when a body gives both
    selection::Request request;  // poses, frames, top_k and `all`; its dataset is the daemon's to fill in
};

// `cascades` are the names of the daemon's cascades (selection/cascades). Throws InputError naming the request field
// that is wrong ("cascade", "object_pose", "frames/1/pose.orientation", "top_k"), the cascade checked first.
SelectRequest decode_select_request(const nlohmann::json& body, const std::vector<std::string>& cascades);

struct DatasetRequest {
    std::string name;  // what later selections call it
    std::string file;  // the dataset file, read on a worker
};

// POST /datasets: {"name": ..., "file": ...}, both non-empty strings.
DatasetRequest decode_dataset_request(const nlohmann::json& body);

struct ToolTestRequest {
    uint8_t led = 0;     // bits: red, green, blue
    uint8_t relays = 0;  // bits: two-finger, suction
};

// POST /tool/test: {"led": 0..7, "relays": 0..3}, both required.
ToolTestRequest decode_tool_test_request(const nlohmann::json& body);

// POST /tool/configure: the handler tool's timings by name (handler_protocol::configuration_field_names), each 0
// (keep the tool's) or within the field's range; a field left out is 0.
handler_protocol::Configuration decode_tool_configuration(const nlohmann::json& body);

// How far from the object's frame a grasp placed by hand may lie: far beyond any cell (a pose of 1e308 m was once
// accepted and journaled).
constexpr double max_manual_reach_m = 10.0;

struct ManualGraspRequest {
    geometry::Pose pose;                      // the TCP in the object's frame
    std::optional<std::vector<double>> dofs;  // the tool's configured DOFs when none are given
};

// POST /grasps/manual: {"pose": ..., "dofs": [...]}, the pose within max_manual_reach_m, the DOFs finite.
ManualGraspRequest decode_manual_grasp_request(const nlohmann::json& body);

}  // namespace grasp::daemon
