// joints (thesis §4.2.8, docs/domain.md §7): a candidate is kept when the robot reaches it and its approach pose within
// its joint limits. The robot is a URDF chain from chain_start (at the request's frame of that name, or the world
// origin) to chain_end (the TCP, unless tcp_offset gives the TCP in the chain end's frame). Each solve has `insist`
// random restarts (and `timeout` seconds as a safety cap); every solution is checked with KDL's forward kinematics. The
// solutions go into the answer as the details "joints" and "approach_joints". A filter: it adds no cost.
#include "ik_solver.hpp"

#include <grasp/geometry/pose_json.hpp>
#include <grasp/sdk/scoring.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace {

using grasp::sdk::Error;

enum Verdict : int32_t { unreachable = 16, approach_unreachable = 17, cut_short = 18 };

Eigen::Isometry3d pose_from_config(const nlohmann::json& pose) {
    try {
        return grasp::geometry::pose_from_json(pose, "tcp_offset").isometry();
    } catch (const grasp::geometry::PoseError& e) {
        throw Error(GRASP_ERROR_INVALID_CONFIG, e.what());
    }
}

// A seed per target, so a candidate's answer does not depend on the batch it came in.
uint64_t seed_of(const Eigen::Isometry3d& target) {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 16; ++i) {
        uint64_t bits = 0;
        const double value = target.matrix().data()[i];
        std::memcpy(&bits, &value, sizeof bits);
        h = (h ^ bits) * 0xff51afd7ed558ccdull;
        h ^= h >> 29;
    }
    return h;
}

class Joints final : public grasp::sdk::ScoringPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.scoring.joints")
            .name("joints")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description(
                "Discards candidates the robot (a URDF chain) cannot reach, or whose approach pose it cannot reach, "
                "within its joint limits.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC | GRASP_FLAG_EXPENSIVE)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "urdf_file": {"type": "string", "minLength": 1, "examples": ["robots/ur5_robot.urdf"],
                  "description": "the robot's URDF, relative to the cascade's folder (or one grasp ships: robots/ur5_robot.urdf)"},
    "urdf_param": {"type": "string", "minLength": 1,
                   "description": "the thesis' name: accepted when it names a file, as urdf_file"},
    "chain_start": {"type": "string", "minLength": 1, "examples": ["base_link"], "description": "first link of the chain"},
    "chain_end": {"type": "string", "minLength": 1, "examples": ["ee_link"], "description": "last link (the TCP unless tcp_offset)"},
    "tcp_offset": {"type": "object", "description": "the TCP in the chain end's frame",
                   "properties": {"position": {"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}}, "additionalProperties": false},
                                  "orientation": {"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}, "w": {"type": "number"}}, "additionalProperties": false}},
                   "additionalProperties": false},
    "timeout": {"type": "number", "exclusiveMinimum": 0, "default": 1.0, "description": "seconds per solve: a safety cap; insist and 80 iterations per attempt bound the work"},
    "insist": {"type": "integer", "minimum": 0, "maximum": 10000, "default": 10, "description": "random restarts per solve"},
    "approach_offset": {"type": "number", "minimum": 0, "default": 0.1,
                        "description": "metres back along the approach axis to the approach pose; 0 solves the candidate only"},
    "position_tolerance": {"type": "number", "exclusiveMinimum": 0, "default": 1e-5, "description": "metres"},
    "orientation_tolerance": {"type": "number", "exclusiveMinimum": 0, "default": 1e-5, "description": "radians"}
  },
  "required": ["chain_start", "chain_end"],
  "additionalProperties": false
})schema");

    Joints(const grasp::sdk::Host& host, const nlohmann::json& json) :
        chain_(load(host, grasp::sdk::Config(json))), solver_(chain_, options(grasp::sdk::Config(json))) {
        const grasp::sdk::Config config(json);
        chain_start_ = config.require<std::string>("chain_start");
        approach_offset_ = config.require<double>("approach_offset");
        if (!(approach_offset_ >= 0.0))
            throw Error(GRASP_ERROR_INVALID_CONFIG, "approach_offset: must not be negative");
        if (json.contains("tcp_offset")) tcp_offset_ = pose_from_config(json.at("tcp_offset"));
    }

    // Thread-safe: nothing is kept between calls.
    void score(const grasp_scoring_context& context, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        // The chain start sits at the request's frame of that name, or at the world origin.
        const auto base = grasp::sdk::frame_in_world(context, chain_start_);
        const Eigen::Isometry3d world_to_base = base ? base->inverse() : Eigen::Isometry3d::Identity();
        const Eigen::Isometry3d end_from_tcp = tcp_offset_.inverse();
        grasp::sdk::score_in_world(
            context, candidates, output, [&](std::size_t i, const Eigen::Isometry3d& pose) -> int32_t {
                const Eigen::Isometry3d target = world_to_base * pose * end_from_tcp;
                const grasp::joints::IkResult grasp = solver_.solve(target, solver_.middle(), seed_of(target));
                if (!grasp.solution) return grasp.cut_short ? cut_short : unreachable;
                emit(output, i, "joints", *grasp.solution);
                if (approach_offset_ == 0.0) return GRASP_VERDICT_KEEP;
                const Eigen::Isometry3d approach =
                    world_to_base * grasp::sdk::approach_of(pose, approach_offset_) * end_from_tcp;
                const grasp::joints::IkResult before = solver_.solve(approach, *grasp.solution, seed_of(approach));
                if (!before.solution) return before.cut_short ? cut_short : approach_unreachable;
                emit(output, i, "approach_joints", *before.solution);
                return GRASP_VERDICT_KEEP;
            });
    }

    const char* describe_verdict(int32_t verdict) const override {
        switch (verdict) {
        case unreachable:
            return "no IK solution within the joint limits";
        case approach_unreachable:
            return "no IK solution within the joint limits for the approach pose";
        case cut_short:
            return "the IK solve hit its timeout (a safety cap) before its restarts ended: raise timeout, or this "
                   "answer depends on the machine's load";
        default:
            return grasp::sdk::describe_common_verdict(verdict);
        }
    }

private:
    static grasp::joints::KinematicChain load(const grasp::sdk::Host& host, const grasp::sdk::Config& config) {
        std::string file = config.get<std::string>("urdf_file", "");
        const std::string param = config.get<std::string>("urdf_param", "");
        if (!file.empty() && !param.empty())
            throw Error(GRASP_ERROR_INVALID_CONFIG, "urdf_param: give urdf_file or urdf_param, not both");
        if (file.empty()) {
            if (param.empty()) throw Error(GRASP_ERROR_INVALID_CONFIG, "urdf_file: required (the robot's URDF)");
            if (!std::filesystem::is_regular_file(host.resolve_path(param))) {
                throw Error(GRASP_ERROR_INVALID_CONFIG,
                            "urdf_param: '" + param +
                                "' is not a file (a ROS parameter cannot be read here); give the URDF as urdf_file");
            }
            file = param;
        }
        const std::string path = host.resolve_path(file);
        if (!std::filesystem::is_regular_file(path))
            throw Error(GRASP_ERROR_INVALID_CONFIG, "urdf_file: " + path + " does not exist");
        try {
            return grasp::joints::KinematicChain::from_urdf(path, config.require<std::string>("chain_start"),
                                                            config.require<std::string>("chain_end"));
        } catch (const std::runtime_error& e) {
            throw Error(GRASP_ERROR_INVALID_CONFIG, e.what());
        }
    }

    static grasp::joints::IkOptions options(const grasp::sdk::Config& config) {
        grasp::joints::IkOptions o;
        o.timeout = std::chrono::duration<double>(config.require<double>("timeout"));
        o.restarts = static_cast<int>(config.require<int64_t>("insist"));
        o.position_tolerance = config.require<double>("position_tolerance");
        o.orientation_tolerance = config.require<double>("orientation_tolerance");
        if (!(o.timeout.count() > 0.0)) throw Error(GRASP_ERROR_INVALID_CONFIG, "timeout: must be positive");
        if (o.restarts < 0) throw Error(GRASP_ERROR_INVALID_CONFIG, "insist: must not be negative");
        if (!(o.position_tolerance > 0.0) || !(o.orientation_tolerance > 0.0)) {
            throw Error(GRASP_ERROR_INVALID_CONFIG, "position_tolerance, orientation_tolerance: must be positive");
        }
        return o;
    }

    static void emit(grasp_scoring_output& output, std::size_t i, const char* key, const Eigen::VectorXd& q) {
        if (output.emit_detail)
            output.emit_detail(output.detail_data, i, key, q.data(), static_cast<uint64_t>(q.size()));
    }

    grasp::joints::KinematicChain chain_;
    grasp::joints::IkSolver solver_;
    std::string chain_start_;
    double approach_offset_ = 0.1;
    Eigen::Isometry3d tcp_offset_ = Eigen::Isometry3d::Identity();
};

}  // namespace

GRASP_EXPORT_PLUGINS(Joints)
