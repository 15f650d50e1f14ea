// What the web GUI reads to draw (docs/gui.md): the scene (the object's model, the gripper's description, the
// robot's URDF, each a file the configuration names and nothing else) and datasets as JSON. graspd and `grasp view`
// both answer these.
#pragma once

#include <grasp/web/http_api.hpp>
#include <grasp/web/routes.hpp>
#include <grasp/web/shared_files.hpp>
#include <grasp/web/viewer_scene.hpp>
#include <grasp/dataset/candidate.hpp>
#include <grasp/selection/selector.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace grasp::web {

using NamedDatasets = std::map<std::string, std::shared_ptr<const selection::PreparedDataset>>;

// Per candidate id, what an evaluation report (grasp evaluate --json) says of it: trials, successes, outcomes.
using EvaluationByCandidate = std::map<std::string, nlohmann::json>;

// The first dataset of an evaluation report, by candidate id. Throws InputError naming the file.
EvaluationByCandidate load_evaluation_report(const std::filesystem::path& file);

class ViewerEndpoints {
public:
    // Reads the gripper description now, so that a bad one is an error at start; throws InputError.
    explicit ViewerEndpoints(ViewerScene scene, EvaluationByCandidate evaluation = {});

    // What answer() serves, in docs/api.md's order: GET /scene, /scene/object_model, /scene/robot,
    // /scene/gripper_urdf, /scene/gripper_package/PATH, /datasets and /datasets/NAME.
    static std::vector<Endpoint> endpoints();

    // The answer to one of endpoints(); nothing for any other method and path (a host routes by its own table, which
    // holds these, and answers 404 or 405 itself).
    std::optional<ApiResponse> answer(const std::string& method, const std::string& path,
                                      const NamedDatasets& datasets) const;

private:
    struct Route {
        Endpoint endpoint;
        ApiResponse (ViewerEndpoints::*answer)(const std::string& placeholder, const NamedDatasets& datasets) const;
    };
    static const std::vector<Route>& routes();

    ApiResponse scene(const std::string&, const NamedDatasets&) const;
    ApiResponse object_model(const std::string&, const NamedDatasets&) const;
    ApiResponse robot(const std::string&, const NamedDatasets&) const;
    ApiResponse gripper_urdf(const std::string&, const NamedDatasets&) const;
    ApiResponse gripper_package(const std::string& relative, const NamedDatasets&) const;
    ApiResponse dataset_list(const std::string&, const NamedDatasets& datasets) const;
    ApiResponse dataset(const std::string& escaped_name, const NamedDatasets& datasets) const;
    ApiResponse file_response(const std::filesystem::path& file, const char* content_type) const;

    ViewerScene scene_;
    nlohmann::json drawings_;  // web/gripper_drawing.hpp
    EvaluationByCandidate evaluation_;
    // Answering is const; the copies it shares are a cache. Held by pointer: SharedFiles's mutex does not move.
    std::unique_ptr<SharedFiles> files_ = std::make_unique<SharedFiles>();
};

}  // namespace grasp::web
