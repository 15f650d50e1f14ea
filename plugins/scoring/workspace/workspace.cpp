// workspace (thesis §4.2.9, docs/domain.md §7): spherical limits about the ws_base_frame's origin (azimuth about its z
// from its x axis, polar from its +z, radius), checked for the candidate and for its approach position (approach_offset
// metres back along the candidate's approach axis). A filter: it adds no cost.
#include <grasp/geometry/pose.hpp>
#include <grasp/sdk/scoring.hpp>

#include <array>

namespace {

using grasp::sdk::Error;

enum Verdict : int32_t {
    radius_out = 16,
    azimuth_out,
    polar_out,
    approach_radius_out,
    approach_azimuth_out,
    approach_polar_out,
};

struct Range {
    double min, max;
    bool contains(double value) const { return value >= min && value <= max; }
};

class Workspace final : public grasp::sdk::ScoringPlugin {
public:
    static constexpr auto metadata = grasp::sdk::Metadata()
                                         .id("org.adaptive-grasp.scoring.workspace")
                                         .name("workspace")
                                         .vendor("Adaptive Grasp Planner")
                                         .version("1.0.0")
                                         .description(
                                             "Discards candidates whose position or approach position is outside "
                                             "spherical limits about a workspace frame.")
                                         .license("Apache-2.0")
                                         .flags(GRASP_FLAG_DETERMINISTIC)
                                         .config_schema(R"schema({
  "type": "object",
  "properties": {
    "ws_base_frame": {"type": "string", "minLength": 1, "examples": ["picking_box_center"],
                      "description": "the sphere's centre; its z axis is the polar reference (a frame of the request)"},
    "min_azimuth_threshold": {"type": "number", "minimum": -180, "maximum": 180, "default": -180, "description": "degrees"},
    "max_azimuth_threshold": {"type": "number", "minimum": -180, "maximum": 180, "default": 180, "description": "degrees"},
    "min_polar_threshold": {"type": "number", "minimum": -180, "maximum": 180, "default": -180,
                            "description": "degrees from +z; the polar angle is never negative, so [-a, a] means polar <= a"},
    "max_polar_threshold": {"type": "number", "minimum": -180, "maximum": 180, "default": 180, "description": "degrees"},
    "min_radius_threshold": {"type": "number", "minimum": 0, "default": 0, "description": "metres"},
    "max_radius_threshold": {"type": "number", "minimum": 0, "default": 0, "description": "metres; 0: no upper limit"},
    "approach_offset": {"type": "number", "minimum": 0, "default": 0.1,
                        "description": "metres back along the approach axis to the approach position; 0 checks the candidate only"},
    "plot_ws": {"type": "boolean", "default": false, "description": "accepted for the thesis' files; there is no viewer"}
  },
  "required": ["ws_base_frame"],
  "additionalProperties": false
})schema");

    Workspace(const grasp::sdk::Host& host, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        if (config.require<bool>("plot_ws")) host.info("plot_ws: there is no 3-D viewer here; the setting is ignored");
        frame_ = config.require<std::string>("ws_base_frame");
        azimuth_ = range(config, "azimuth", -180.0, 180.0);
        polar_ = range(config, "polar", -180.0, 180.0);
        radius_ = range(config, "radius", 0.0, 0.0);
        if (radius_.max == 0.0) radius_.max = std::numeric_limits<double>::infinity();
        approach_offset_ = config.require<double>("approach_offset");
    }

    void prepare(const grasp_scoring_context& context) override {
        const auto frame = grasp::sdk::frame_in_world(context, frame_);
        if (!frame)
            throw Error(GRASP_ERROR_INVALID_ARGUMENT, "ws_base_frame '" + frame_ + "' is not a frame of the request");
        world_to_workspace_ = frame->inverse();
    }

    void score(const grasp_scoring_context& context, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        grasp::sdk::score_in_world(context, candidates, output,
                                   [&](std::size_t, const Eigen::Isometry3d& pose) { return check(pose); });
    }

    const char* describe_verdict(int32_t verdict) const override {
        switch (verdict) {
        case radius_out:
            return "candidate outside the radius limits";
        case azimuth_out:
            return "candidate outside the azimuth limits";
        case polar_out:
            return "candidate outside the polar limits";
        case approach_radius_out:
            return "approach position outside the radius limits";
        case approach_azimuth_out:
            return "approach position outside the azimuth limits";
        case approach_polar_out:
            return "approach position outside the polar limits";
        default:
            return grasp::sdk::describe_common_verdict(verdict);
        }
    }

private:
    static Range range(const grasp::sdk::Config& config, const std::string& name, double low, double high) {
        const Range r{config.get<double>("min_" + name + "_threshold", low),
                      config.get<double>("max_" + name + "_threshold", high)};
        if (!(r.min <= r.max) && !(name == "radius" && r.max == 0.0)) {
            throw Error(GRASP_ERROR_INVALID_CONFIG,
                        "min_" + name + "_threshold: must not exceed max_" + name + "_threshold");
        }
        return r;
    }

    // 0 when `position` (in the world) is inside; else the first limit it breaks, counted from `first`.
    int32_t outside(const Eigen::Vector3d& world, int32_t first) const {
        const Eigen::Vector3d p = world_to_workspace_ * world;
        const double radius = p.norm();
        if (!radius_.contains(radius)) return first;
        const double azimuth = grasp::geometry::radians_to_degrees(std::atan2(p.y(), p.x()));
        if (!azimuth_.contains(azimuth)) return first + 1;
        const double polar =
            radius > 0.0 ? grasp::geometry::radians_to_degrees(std::acos(std::clamp(p.z() / radius, -1.0, 1.0))) : 0.0;
        if (!polar_.contains(polar)) return first + 2;
        return GRASP_VERDICT_KEEP;
    }

    int32_t check(const Eigen::Isometry3d& candidate) const {
        if (const int32_t v = outside(candidate.translation(), radius_out)) return v;
        if (approach_offset_ == 0.0) return GRASP_VERDICT_KEEP;
        return outside(grasp::sdk::approach_of(candidate, approach_offset_).translation(), approach_radius_out);
    }

    std::string frame_;
    Range azimuth_{}, polar_{}, radius_{};
    double approach_offset_ = 0.1;
    Eigen::Isometry3d world_to_workspace_ = Eigen::Isometry3d::Identity();
};

}  // namespace

GRASP_EXPORT_PLUGINS(Workspace)
