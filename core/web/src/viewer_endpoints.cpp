#include <grasp/config/plugin_config.hpp>
#include <grasp/dataset/candidate_json.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/geometry/pose_json.hpp>
#include <grasp/util/file_text.hpp>
#include <grasp/util/json_text.hpp>
#include <grasp/web/gripper_drawing.hpp>
#include <grasp/web/viewer_endpoints.hpp>

#include <algorithm>

namespace grasp::web {

using nlohmann::json;

namespace {

std::string lower_extension(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension.empty() ? extension : extension.substr(1);
}

}  // namespace

EvaluationByCandidate load_evaluation_report(const std::filesystem::path& file) {
    std::string why;
    const std::optional<json> parsed = parse_json(config::read_text_file(file), &why);
    const auto refuse = [&](const std::string& what) {
        throw InputError({{Severity::error, {file, 1, 1}, "datasets", what}});
    };
    if (!parsed) refuse(why + ": expected the report of grasp evaluate --json");
    const json& report = *parsed;
    if (!report.is_object() || !report.contains("datasets") || !report["datasets"].is_array() ||
        report["datasets"].empty()) {
        refuse("expected an evaluation report (grasp evaluate --json) with at least one dataset");
    }
    EvaluationByCandidate by_id;
    for (const json& candidate : report["datasets"][0].value("candidates", json::array())) {
        if (!candidate.is_object() || !candidate.contains("id") || !candidate["id"].is_string()) {
            refuse("a candidate of the report has no id");
        }
        json judged = candidate;
        judged.erase("id");
        by_id[candidate["id"].get<std::string>()] = std::move(judged);
    }
    return by_id;
}

// A file of the gripper's URDF package, by its path inside it; anything that resolves outside the package (through
// "..", an absolute path or a link) is a 404, as a file that is not there.
namespace {

ApiResponse no_such(const std::string& what) { return api_error(404, "this scene has no " + what, "path"); }

}  // namespace

ApiResponse ViewerEndpoints::gripper_package(const std::string& relative, const NamedDatasets&) const {
    if (scene_.gripper_urdf.empty()) return no_such("gripper_package/" + relative);
    std::error_code error;
    const std::filesystem::path root =
        std::filesystem::canonical(scene_.gripper_urdf.parent_path().parent_path(), error);
    const std::filesystem::path wanted = std::filesystem::weakly_canonical(root / relative, error);
    const auto [end, where] = std::mismatch(root.begin(), root.end(), wanted.begin(), wanted.end());
    if (error || relative.empty() || relative.front() == '/' || end != root.end() ||
        !std::filesystem::is_regular_file(wanted)) {
        return api_error(404, "the gripper's package has no " + relative, "path");
    }
    return file_response(wanted, "application/octet-stream");
}

ApiResponse ViewerEndpoints::file_response(const std::filesystem::path& file, const char* content_type) const {
    try {
        return {200, {}, files_->read(file), content_type};
    } catch (const std::exception& e) {
        return api_error(500, "cannot read " + file.string() + ": " + e.what());
    }
}

ViewerEndpoints::ViewerEndpoints(ViewerScene scene, EvaluationByCandidate evaluation) :
    scene_(std::move(scene)), evaluation_(std::move(evaluation)) {
    drawings_ = gripper_drawings(scene_.gripper, scene_.registry);
    for (const auto* model : {&scene_.object_model, &scene_.robot, &scene_.gripper_urdf}) {
        if (const auto why = model->empty() ? std::nullopt : not_a_regular_file(*model)) {
            throw InputError({{Severity::error, {*model, 0, 0}, "", *why}});
        }
    }
}

const std::vector<ViewerEndpoints::Route>& ViewerEndpoints::routes() {
    static const std::vector<Route> table = {
        {{"GET", "/scene"}, &ViewerEndpoints::scene},
        {{"GET", "/scene/object_model"}, &ViewerEndpoints::object_model},
        {{"GET", "/scene/robot"}, &ViewerEndpoints::robot},
        {{"GET", "/scene/gripper_urdf"}, &ViewerEndpoints::gripper_urdf},
        {{"GET", "/scene/gripper_package/PATH"}, &ViewerEndpoints::gripper_package},
        {{"GET", "/datasets"}, &ViewerEndpoints::dataset_list},
        {{"GET", "/datasets/NAME"}, &ViewerEndpoints::dataset},
    };
    return table;
}

std::vector<Endpoint> ViewerEndpoints::endpoints() {
    std::vector<Endpoint> out;
    for (const Route& route : routes()) out.push_back(route.endpoint);
    return out;
}

std::optional<ApiResponse> ViewerEndpoints::answer(const std::string& method, const std::string& path,
                                                   const NamedDatasets& datasets) const {
    const RouteMatch match = match_endpoint(routes(), method, path);
    if (!match.index) return std::nullopt;
    return (this->*routes()[*match.index].answer)(match.placeholder, datasets);
}

ApiResponse ViewerEndpoints::scene(const std::string&, const NamedDatasets&) const {
    json body = drawings_;
    body["object_model"] = nullptr;
    body["robot"] = nullptr;
    if (!scene_.object_model.empty()) {
        body["object_model"] = {{"url", "/scene/object_model"},
                                {"format", lower_extension(scene_.object_model)},
                                {"scale", scene_.object_scale},
                                {"file", scene_.object_model.filename().string()}};
    }
    if (!scene_.robot.empty()) body["robot"] = {{"url", "/scene/robot"}, {"file", scene_.robot.filename().string()}};
    body["gripper_urdf"] = nullptr;
    if (!scene_.gripper_urdf.empty()) {
        const auto& t = scene_.gripper_urdf_tcp;
        body["gripper_urdf"] = {{"url", "/scene/gripper_urdf"},
                                {"package_url", "/scene/gripper_package/"},
                                {"file", scene_.gripper_urdf.filename().string()},
                                {"tcp", {{"position", {t[0], t[1], t[2]}}, {"orientation", {t[3], t[4], t[5], t[6]}}}}};
    }
    return {200, std::move(body)};
}

ApiResponse ViewerEndpoints::object_model(const std::string&, const NamedDatasets&) const {
    if (scene_.object_model.empty()) return no_such("object_model");
    return file_response(scene_.object_model, "application/octet-stream");
}

ApiResponse ViewerEndpoints::robot(const std::string&, const NamedDatasets&) const {
    if (scene_.robot.empty()) return no_such("robot");
    return file_response(scene_.robot, "application/xml");
}

ApiResponse ViewerEndpoints::gripper_urdf(const std::string&, const NamedDatasets&) const {
    if (scene_.gripper_urdf.empty()) return no_such("gripper_urdf");
    return file_response(scene_.gripper_urdf, "application/xml");
}

ApiResponse ViewerEndpoints::dataset_list(const std::string&, const NamedDatasets& datasets) const {
    json list = json::array();
    for (const auto& [name, dataset] : datasets) {
        list.push_back({{"name", name}, {"candidates", dataset->candidates().size()}});
    }
    return {200, {{"datasets", std::move(list)}}};
}

ApiResponse ViewerEndpoints::dataset(const std::string& escaped_name, const NamedDatasets& datasets) const {
    const std::optional<std::string> decoded = percent_decoded(escaped_name);
    if (!decoded) return api_error(400, "a dataset's name has no NUL and no malformed %-escape", "name");
    const std::string& name = *decoded;
    const auto found = datasets.find(name);
    if (found == datasets.end()) return api_error(404, "no dataset named '" + name + "'", "name");
    json candidates = json::array();
    for (const dataset::Candidate& c : found->second->candidates()) {
        json entry = dataset::to_json(c);
        if (const auto judged = evaluation_.find(c.id); judged != evaluation_.end())
            entry["evaluation"] = judged->second;
        candidates.push_back(std::move(entry));
    }
    return {
        200,
        {{"name", name}, {"file", found->second->source().filename().string()}, {"candidates", std::move(candidates)}}};
}

}  // namespace grasp::web
