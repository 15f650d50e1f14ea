// collision (thesis §4.2.10, docs/domain.md §7): counts the scene points inside the gripper's collision boxes (given in
// the TCP frame, fingers closed) swept along the fingers' closing motion, from the candidate's pre-grasp width to its
// grasp width; more than collision_threshold points discards the candidate. The scene is the request's cloud, or a
// PCD/PLY file named in the configuration (read with PCL), indexed once per request; the optional voxel filter
// (centroid per voxel, as PCL's VoxelGrid, in the world frame) is done by the index in the same pass, which is several
// times faster than VoxelGrid (docs/performance.md).
#include "scene_index.hpp"

#include <grasp/sdk/scoring.hpp>

#include <grasp/scene/scene_files.hpp>
#include <grasp/util/diagnostic.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

namespace {

using collision::OrientedBox;
using collision::SceneIndex;
using grasp::sdk::Error;

constexpr int32_t in_collision = 16;

struct Box {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the TCP frame, fingers closed
    Eigen::Vector3d dimension = Eigen::Vector3d::Zero();
};

Box box_from_config(const std::string& name, const nlohmann::json& config) {
    const auto value = [&](const char* section, const char* axis, double fallback) {
        const nlohmann::json part = config.value(section, nlohmann::json::object());
        if (!part.is_object())
            throw Error(GRASP_ERROR_INVALID_CONFIG, "collisions/shapes/" + name + "/" + section + ": expected a map");
        return part.value(axis, fallback);
    };
    Box box;
    box.pose.translation() =
        Eigen::Vector3d(value("position", "x", 0), value("position", "y", 0), value("position", "z", 0));
    const Eigen::Quaterniond q(value("orientation", "w", 1), value("orientation", "x", 0), value("orientation", "y", 0),
                               value("orientation", "z", 0));
    if (!(q.norm() > 0.0))
        throw Error(GRASP_ERROR_INVALID_CONFIG, "collisions/shapes/" + name + "/orientation: the quaternion is zero");
    box.pose.linear() = q.normalized().toRotationMatrix();
    box.dimension = Eigen::Vector3d(value("dimension", "x", 0), value("dimension", "y", 0), value("dimension", "z", 0));
    if (!(box.dimension.minCoeff() > 0.0)) {
        throw Error(GRASP_ERROR_INVALID_CONFIG,
                    "collisions/shapes/" + name + "/dimension: every side must be positive");
    }
    return box;
}

// xyz floats from a PCD or PLY file, in the file's frame, through the scene reader (which checks a PCD header before
// PCL sees it: PCL crashes on some that are not).
std::vector<float> read_cloud(const std::string& path) {
    try {
        return grasp::scene::read_point_cloud(path).xyz;
    } catch (const grasp::InputError& e) {
        throw Error(GRASP_ERROR_INVALID_CONFIG, "cloud_file: " + e.diagnostics().front().to_string());
    }
}

class Collision final : public grasp::sdk::ScoringPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.scoring.collision")
            .name("collision")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description(
                "Discards candidates whose finger boxes, swept from the pre-grasp to the grasp width, hold more scene "
                "points than collision_threshold.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC | GRASP_FLAG_EXPENSIVE)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "cloud_file": {"type": "string", "minLength": 1, "description": "a PCD or PLY scene, used when the request has no cloud"},
    "cloud_topic": {"type": "string", "minLength": 1, "description": "the thesis' name: accepted when it names a file"},
    "cloud_frame": {"type": "string", "default": "world", "description": "the frame of cloud_file's points"},
    "collision_threshold": {"type": "integer", "minimum": 0, "default": 0,
                            "description": "more scene points than this inside the boxes discards the candidate"},
    "voxel_grid_filter": {"type": "object", "additionalProperties": false, "properties": {
        "activate": {"type": "boolean", "default": false},
        "leaf_sizes": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0}, "minItems": 3, "maxItems": 3,
                       "default": [0.002, 0.002, 0.002], "description": "metres"}}},
    "collisions": {"type": "object", "additionalProperties": false, "properties": {
        "gripper_tcp_frame": {"type": "string", "description": "the frame the shapes are given in (the TCP); informative"},
        "show_shapes": {"type": "boolean", "default": false, "description": "accepted for the thesis' files; there is no viewer"},
        "shapes": {"type": "object", "description": "<n>_box entries: position, orientation and dimension, in the TCP frame with the fingers closed",
                   "examples": [{"0_box": {"position": {"x": 0, "y": 0.0055, "z": 0.011}, "dimension": {"x": 0.02, "y": 0.011, "z": 0.022}},
                                 "1_box": {"position": {"x": 0, "y": -0.0055, "z": 0.011}, "dimension": {"x": 0.02, "y": 0.011, "z": 0.022}}}],
                   "additionalProperties": {"type": "object", "additionalProperties": false, "properties": {
                       "position": {"type": "object"}, "orientation": {"type": "object"}, "dimension": {"type": "object"}}}}},
        "examples": [{"shapes": {"0_box": {"position": {"x": 0, "y": 0.0055, "z": 0.011}, "dimension": {"x": 0.02, "y": 0.011, "z": 0.022}},
                                 "1_box": {"position": {"x": 0, "y": -0.0055, "z": 0.011}, "dimension": {"x": 0.02, "y": 0.011, "z": 0.022}}}}]},
    "closing_axis": {"type": "string", "enum": ["x", "y"], "default": "y", "description": "the TCP axis the fingers close along"},
    "width_parameters": {"type": "object", "default": {"1": [2, 3], "2": [0, 1]},
                         "description": "per gripper type: the indices of the pre-grasp and grasp widths in gripper/parameters (the registry's layouts); other types are not swept",
                         "additionalProperties": {"type": "array", "items": {"type": "integer", "minimum": 0}, "minItems": 2, "maxItems": 2}},
    "index_cell": {"type": "number", "exclusiveMinimum": 0, "default": 0.01, "description": "metres; the scene index's cell"}
  },
  "required": ["collisions"],
  "additionalProperties": false
})schema");

    Collision(const grasp::sdk::Host& host, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        threshold_ = static_cast<std::size_t>(config.require<int64_t>("collision_threshold"));
        cloud_frame_ = config.require<std::string>("cloud_frame");
        index_cell_ = config.require<double>("index_cell");
        closing_axis_ = config.require<std::string>("closing_axis") == "x" ? 0 : 1;
        read_voxel_filter(json.value("voxel_grid_filter", nlohmann::json::object()));
        read_shapes(json.at("collisions"));
        read_widths(json.value("width_parameters", nlohmann::json{{"1", {2, 3}}, {"2", {0, 1}}}));
        std::string file = config.get<std::string>("cloud_file", "");
        const std::string topic = config.get<std::string>("cloud_topic", "");
        if (file.empty() && !topic.empty()) {
            if (!std::filesystem::is_regular_file(host.resolve_path(topic))) {
                throw Error(GRASP_ERROR_INVALID_CONFIG, "cloud_topic: '" + topic +
                                                            "' is not a file (a ROS topic cannot be read here); "
                                                            "give the scene as cloud_file or in the request");
            }
            file = topic;
        }
        if (!file.empty()) file_points_ = read_cloud(host.resolve_path(file));
    }

    void prepare(const grasp_scoring_context& context) override {
        collision::PointSource source{};
        if (context.scene_cloud != nullptr && context.scene_cloud->count > 0) {
            const grasp_point_cloud_view& cloud = *context.scene_cloud;
            if (cloud.xyz == nullptr || cloud.stride < 3 * sizeof(float))
                throw Error(GRASP_ERROR_INVALID_ARGUMENT, "the scene cloud has no points");
            source = {cloud.xyz, cloud.count, cloud.stride,
                      frame(context, cloud.frame_id ? cloud.frame_id : "").cast<float>()};
        } else if (file_points_) {
            source = {file_points_->data(), file_points_->size() / 3, 3 * sizeof(float),
                      frame(context, cloud_frame_).cast<float>()};
        } else {
            throw Error(GRASP_ERROR_INVALID_ARGUMENT,
                        "collision needs a scene cloud: in the request (--cloud) or as cloud_file");
        }
        // Indexed in the world frame, like the candidates, straight from the borrowed points.
        auto index = std::make_shared<const SceneIndex>(
            source, index_cell_, voxel_ ? std::optional<Eigen::Vector3d>(leaf_.cast<double>()) : std::nullopt);
        const std::lock_guard<std::mutex> lock(index_mutex_);
        index_ = std::move(index);
    }

    // Thread-safe: `prepare` swaps in a new index under a lock; `score` keeps the one it started with.
    void score(const grasp_scoring_context& context, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        const std::shared_ptr<const SceneIndex> index = current_index();
        if (!index) throw Error(GRASP_ERROR_INVALID_ARGUMENT, "score before prepare");
        std::vector<OrientedBox> boxes;
        grasp::sdk::score_in_world(context, candidates, output,
                                   [&](std::size_t i, const Eigen::Isometry3d& pose) -> int32_t {
                                       swept_boxes(candidates[i], pose, boxes);
                                       const std::size_t inside = index->count_inside(boxes, threshold_);
                                       if (output.emit_detail) {
                                           const double value = static_cast<double>(inside);
                                           output.emit_detail(output.detail_data, i, "collision_points", &value, 1);
                                       }
                                       return inside > threshold_ ? in_collision : GRASP_VERDICT_KEEP;
                                   });
    }

    const char* describe_verdict(int32_t verdict) const override {
        return verdict == in_collision ? "more scene points in the finger sweep than collision_threshold"
                                       : grasp::sdk::describe_common_verdict(verdict);
    }

private:
    std::shared_ptr<const SceneIndex> current_index() const {
        const std::lock_guard<std::mutex> lock(index_mutex_);
        return index_;
    }

    static Eigen::Isometry3d frame(const grasp_scoring_context& context, const std::string& name) {
        const auto pose = grasp::sdk::frame_in_world(context, name);
        if (!pose)
            throw Error(GRASP_ERROR_INVALID_ARGUMENT,
                        "the scene cloud's frame '" + name + "' is not a frame of the request");
        return *pose;
    }

    void read_voxel_filter(const nlohmann::json& filter) {
        if (!filter.is_object()) throw Error(GRASP_ERROR_INVALID_CONFIG, "voxel_grid_filter: expected a map");
        const grasp::sdk::Config config(filter);
        voxel_ = config.get<bool>("activate", false);
        const auto leaf = config.get<std::vector<double>>("leaf_sizes", {0.002, 0.002, 0.002});
        if (leaf.size() != 3 || !(std::min({leaf[0], leaf[1], leaf[2]}) > 0.0)) {
            throw Error(GRASP_ERROR_INVALID_CONFIG, "voxel_grid_filter/leaf_sizes: three positive sizes");
        }
        leaf_ = Eigen::Vector3f(static_cast<float>(leaf[0]), static_cast<float>(leaf[1]), static_cast<float>(leaf[2]));
    }

    void read_shapes(const nlohmann::json& collisions) {
        if (!collisions.is_object()) throw Error(GRASP_ERROR_INVALID_CONFIG, "collisions: expected a map");
        const grasp::sdk::Config config(collisions);
        config.get<std::string>("gripper_tcp_frame",
                                "");  // type-checked; the shapes are in the TCP frame by definition
        config.get<bool>("show_shapes", false);
        const nlohmann::json shapes = collisions.value("shapes", nlohmann::json::object());
        if (!shapes.is_object() || shapes.empty())
            throw Error(GRASP_ERROR_INVALID_CONFIG, "collisions/shapes: at least one box");
        std::map<long long, Box> ordered;  // <n>_box, in n order
        for (const auto& [name, shape] : shapes.items()) {
            if (!shape.is_object())
                throw Error(GRASP_ERROR_INVALID_CONFIG, "collisions/shapes/" + name + ": expected a map");
            char* end = nullptr;
            const long long order = std::strtoll(name.c_str(), &end, 10);
            if (end == name.c_str() || std::string(end) != "_box" || order < 0 || ordered.count(order)) {
                throw Error(GRASP_ERROR_INVALID_CONFIG,
                            "collisions/shapes/" + name + ": shapes are named <n>_box, each n once");
            }
            ordered.emplace(order, box_from_config(name, shape));
        }
        for (auto& [order, box] : ordered) boxes_.push_back(box);
    }

    void read_widths(const nlohmann::json& widths) {
        if (!widths.is_object()) throw Error(GRASP_ERROR_INVALID_CONFIG, "width_parameters: expected a map");
        for (const auto& [type, indices] : widths.items()) {
            auto index = [](const nlohmann::json& v) { return v.is_number_integer() && v.get<int64_t>() >= 0; };
            if (!indices.is_array() || indices.size() != 2 || !index(indices[0]) || !index(indices[1])) {
                throw Error(GRASP_ERROR_INVALID_CONFIG, "width_parameters/" + type + ": two parameter indices");
            }
            widths_[std::atoi(type.c_str())] = {indices[0].get<std::size_t>(), indices[1].get<std::size_t>()};
        }
    }

    // The boxes of one candidate, in the world. A finger's box at opening w sits w/2 further out along the closing
    // axis than when closed; sweeping it from the pre-grasp to the grasp width covers a box longer along that axis
    // when the box is aligned with it, and several boxes along the way when it is turned.
    void swept_boxes(const grasp_candidate& candidate, const Eigen::Isometry3d& tcp,
                     std::vector<OrientedBox>& out) const {
        out.clear();
        double open = 0.0, closed = 0.0;
        if (const auto it = widths_.find(candidate.gripper_type); it != widths_.end()) {
            const auto [pre, grasp] = it->second;
            if (pre < candidate.gripper_parameter_count && grasp < candidate.gripper_parameter_count) {
                open = std::max(0.0, candidate.gripper_parameters[pre]);
                closed = std::max(0.0, candidate.gripper_parameters[grasp]);
            }
        }
        const double near = std::min(open, closed) / 2.0, far = std::max(open, closed) / 2.0;  // offsets of each finger
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(closing_axis_);
        for (const Box& box : boxes_) {
            const double side = box.pose.translation().dot(axis) >= 0.0 ? 1.0 : -1.0;  // which finger
            const Eigen::Vector3d along = box.pose.linear().transpose() * axis;        // the sweep in box axes
            Eigen::Index aligned_axis = 0;
            const bool aligned = along.cwiseAbs().maxCoeff(&aligned_axis) > 1.0 - 1e-9;
            const Eigen::Vector3d half = box.dimension / 2.0;
            if (aligned || far == near) {
                OrientedBox swept{tcp * box.pose, half};
                swept.pose.translation() = tcp * (box.pose.translation() + side * (near + far) / 2.0 * axis);
                if (aligned) swept.half_extent(aligned_axis) += (far - near) / 2.0;
                out.push_back(swept);
                continue;
            }
            const double step = std::max(1e-4, half.minCoeff());
            const int steps = static_cast<int>(std::ceil((far - near) / step));
            for (int s = 0; s <= steps; ++s) {
                const double offset = near + (far - near) * s / steps;
                OrientedBox placed{tcp * box.pose, half};
                placed.pose.translation() = tcp * (box.pose.translation() + side * offset * axis);
                out.push_back(placed);
            }
        }
    }

    std::size_t threshold_ = 0;
    std::string cloud_frame_;
    double index_cell_ = 0.01;
    int closing_axis_ = 1;
    bool voxel_ = false;
    Eigen::Vector3f leaf_ = Eigen::Vector3f::Constant(0.002f);
    std::vector<Box> boxes_;
    std::map<int32_t, std::pair<std::size_t, std::size_t>> widths_;
    std::optional<std::vector<float>> file_points_;
    mutable std::mutex index_mutex_;
    std::shared_ptr<const SceneIndex> index_;
};

}  // namespace

GRASP_EXPORT_PLUGINS(Collision)
