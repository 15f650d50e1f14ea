#include "frames.hpp"

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/util/yaml_number.hpp>

#include <cmath>

namespace grasp::interop {

namespace {

// The rotation whose columns are a frame's approach axis, closing axis and their cross product: the one frame every
// grasp convention names, whatever letters it gives the axes.
Eigen::Matrix3d grasp_axes(const Eigen::Vector3d& approach, const Eigen::Vector3d& closing) {
    Eigen::Matrix3d axes;
    axes.col(0) = approach;
    axes.col(1) = closing;
    axes.col(2) = approach.cross(closing);
    return axes;
}

// A closing axis for a TCP that has none (a suction cup): any perpendicular, fixed, so that conversions agree.
Eigen::Vector3d closing_or_perpendicular(const dataset::TcpFrame& tcp) {
    if (tcp.closing) return *tcp.closing;
    const Eigen::Vector3d helper =
        std::abs(tcp.approach.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return (helper - helper.dot(tcp.approach) * tcp.approach).normalized();
}

}  // namespace

FormatFrame::FormatFrame(const dataset::FormatConvention& format, Conversion& conversion) :
    approach_(conversion.gripper.tcp.approach), metres_per_unit_(format.metres_per_unit) {
    const dataset::TcpFrame& tcp = conversion.gripper.tcp;
    if (format.posed == dataset::FormatConvention::Posed::by_grasp_frame) {
        const Eigen::Matrix3d rotation = grasp_axes(tcp.approach, closing_or_perpendicular(tcp)) *
                                         grasp_axes(format.approach, format.closing).transpose();
        format_in_tcp_.orientation = Eigen::Quaterniond(rotation);
        return;
    }
    if (tcp.in_base) {
        format_in_tcp_ = tcp.in_base->inverse();
        return;
    }
    conversion.warnings.push_back(
        {Severity::warning,
         {},
         "tcp/in_base",
         format.name + " poses the gripper by its base frame, and neither the registry's gripper type " +
             std::to_string(conversion.gripper.type) +
             " nor a gripper description (--gripper) says where the TCP lies in it: the TCP is taken as the base"});
}

geometry::Pose FormatFrame::from_tcp(const geometry::Pose& tcp) const {
    // A dataset may keep a quaternion a little off unit as it was written (to 1e-5); the rotation it means is the
    // normalised one, and composing with an unnormalised one would scale the TCP's offset from the base.
    geometry::Pose unit = tcp;
    unit.orientation.normalize();
    geometry::Pose posed = unit * format_in_tcp_;
    posed.position /= metres_per_unit_;
    return posed;
}

geometry::Pose FormatFrame::to_tcp(const geometry::Pose& posed) const {
    geometry::Pose in_metres = posed;
    in_metres.position *= metres_per_unit_;
    return in_metres * format_in_tcp_.inverse();
}

Eigen::Vector3d FormatFrame::approach_of(const geometry::Pose& tcp) const {
    return tcp.orientation.normalized() * approach_;
}

const dataset::FormatConvention& convention_of(Format format, const dataset::Registry& registry) {
    const dataset::FormatConvention* convention = registry.format(info(format).convention);
    if (!convention) {
        throw InputError({{Severity::error,
                           {},
                           std::string("formats/") + info(format).convention,
                           "the registry has no convention for this format (configs/registry.yaml has them all)"}});
    }
    return *convention;
}

dataset::Candidate imported_candidate(std::size_t index, const ImportedGrasp& grasp, const Conversion& conversion) {
    dataset::Candidate c;
    c.id = dataset::candidate_id(index);
    c.method_type = sdk::registry::method::imported;
    c.gripper_type = conversion.gripper.type;
    c.pose = grasp.tcp;
    c.dofs = grasp.dofs;
    const auto& jaw = conversion.gripper.jaw;
    std::optional<double> width = grasp.grasp_width;
    if (!width && jaw && !grasp.dofs.empty()) width = jaw->width_for_dof(grasp.dofs[0]);
    if (jaw && width) {
        const double pre_grasp =
            grasp.pre_grasp_width.value_or(std::min(*width * jaw->approach_width_multiplier, jaw->stroke_max_m));
        const dataset::Registry& registry = conversion.registry;
        set_parameter(c, registry, "force", jaw->force_n);
        set_parameter(c, registry, "velocity", jaw->velocity_mps);
        set_parameter(c, registry, "pre_grasp_width", pre_grasp);
        set_parameter(c, registry, "grasp_width", *width);
        set_parameter(c, registry, "release_width",
                      std::min(*width * jaw->release_width_multiplier, jaw->stroke_max_m));
        set_parameter(c, registry, "grasping_model", jaw->grasping_model);
        if (c.dofs.empty()) {
            if (const auto dof = jaw->dof_for_width(*width)) c.dofs.push_back(*dof);
        }
    } else if (!jaw) {
        c.gripper_parameters = conversion.gripper.parameters;
    }
    if (grasp.quality) set_extra_number(c, "quality", *grasp.quality);
    return c;
}

namespace {

void warn_once(Conversion& conversion, const std::filesystem::path& file, const std::string& message) {
    for (const Diagnostic& d : conversion.warnings) {
        if (d.message == message) return;
    }
    conversion.warnings.push_back({Severity::warning, {file, 0, 0}, "", message});
}

}  // namespace

void warn_dropped(Conversion& conversion, const std::filesystem::path& file, Format format, const std::string& what) {
    warn_once(conversion, file, std::string(info(format).name) + " cannot hold " + what + "; not written");
}

void warn_not_kept(Conversion& conversion, const std::filesystem::path& file, const std::string& what) {
    warn_once(conversion, file, what + " not kept: the dataset standard has no place for it");
}

void warn_default(Conversion& conversion, const std::filesystem::path& file, const std::string& candidate_id,
                  const std::string& what) {
    for (const Diagnostic& d : conversion.warnings) {
        if (d.message.rfind(what, 0) == 0) return;
    }
    conversion.warnings.push_back({Severity::warning,
                                   {file, 0, 0},
                                   "",
                                   what + " (for every grasp that has none, the first " + candidate_id + ")"});
}

double value_or_default(Conversion& conversion, const std::filesystem::path& file, const std::string& candidate_id,
                        std::optional<double> value, double fallback, const std::string& what) {
    if (!value) warn_default(conversion, file, candidate_id, "no " + what + ": written as " + yaml_number(fallback));
    return value.value_or(fallback);
}

std::string yaml_text(const std::string& text) {
    std::string yaml = config::json_to_yaml(nlohmann::json(text));
    yaml.pop_back();  // its newline
    return yaml;
}

}  // namespace grasp::interop
