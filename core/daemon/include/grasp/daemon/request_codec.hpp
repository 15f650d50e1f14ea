// The API's request bodies (docs/api.md) decoded apart from the daemon, so that every field's handling is
// unit-tested: POST /select into a selection request, POST /datasets into a dataset to pre-load. Poses are read by
// geometry::pose_from_json, the one pose reader. Every refusal is an InputError naming the request's field.
#pragma once

#include <grasp/selection/selector.hpp>

#include <nlohmann/json.hpp>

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

}  // namespace grasp::daemon
