// TCP_ANGLE_TWIN (thesis §4.1.4.3, Snippet 4.7): one replica per candidate, rotated by Rz, Ry, Rx (ZYX, degrees)
// about its own TCP axes: R' = R · Rz · Ry · Rx, position unchanged. Replicas follow all originals, in order.
#include <grasp/sdk/plugin.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace {

class TcpAngleTwin final : public grasp::sdk::PostprocessingPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.postprocessing.tcp-angle-twin")
            .name("TCP_ANGLE_TWIN")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description(
                "Adds one replica of every candidate rotated about its own TCP axes (ZYX degrees), e.g. the 180 degree "
                "mirror twin of a two-finger grasp.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "Rz": {"type": "number", "default": 180, "description": "degrees about the TCP z (approach) axis, applied first"},
    "Ry": {"type": "number", "default": 0, "description": "degrees about the new y axis"},
    "Rx": {"type": "number", "default": 0, "description": "degrees about the new x axis, applied last"}
  },
  "additionalProperties": false
})schema");

    TcpAngleTwin(const grasp::sdk::Host&, const nlohmann::json& json) {
        const grasp::sdk::Config config(json);
        auto radians = [&](const char* key, double fallback) {
            const double degrees = config.get<double>(key, fallback);
            if (!std::isfinite(degrees))
                throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, std::string(key) + ": must be finite");
            return degrees * std::numbers::pi / 180.0;
        };
        twist_ = Eigen::AngleAxisd(radians("Rz", 180.0), Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(radians("Ry", 0.0), Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(radians("Rx", 0.0), Eigen::Vector3d::UnitX());
    }

    void process(const grasp_dataset_view& input, const grasp::sdk::CandidateSink& output) override {
        const grasp::sdk::Candidates candidates(input.candidates);
        for (std::size_t i = 0; i < candidates.size(); ++i) output.emit(candidates[i], static_cast<int64_t>(i));
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            grasp_candidate twin = candidates[i];
            twin.struct_size = sizeof(grasp_candidate);
            twin.id = nullptr;  // the host numbers replicas after the originals
            const double* q = twin.pose.orientation;
            const Eigen::Quaterniond rotated = (Eigen::Quaterniond(q[3], q[0], q[1], q[2]) * twist_).normalized();
            twin.pose.orientation[0] = rotated.x();
            twin.pose.orientation[1] = rotated.y();
            twin.pose.orientation[2] = rotated.z();
            twin.pose.orientation[3] = rotated.w();
            output.emit(twin, static_cast<int64_t>(i), "TCP angle twin");
        }
    }

private:
    Eigen::Quaterniond twist_ = Eigen::Quaterniond::Identity();
};

}  // namespace

GRASP_EXPORT_PLUGINS(TcpAngleTwin)
