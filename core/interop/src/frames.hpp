// Poses between the dataset standard's TCP and a format's own frame, from the two conventions (the format's in the
// registry, the gripper type's TCP): what every reader and writer shares.
#pragma once

#include <grasp/dataset/registry.hpp>
#include <grasp/geometry/pose.hpp>
#include <grasp/interop/formats.hpp>

#include <string>

namespace grasp::interop {

class FormatFrame {
public:
    // Warns once in `conversion` when the format is posed by the gripper's base and the TCP's place in it is unknown.
    FormatFrame(const dataset::FormatConvention& format, Conversion& conversion);

    // The format's pose (its lengths in its unit) of a grasp whose TCP is at `tcp` (metres), and back.
    geometry::Pose from_tcp(const geometry::Pose& tcp) const;
    geometry::Pose to_tcp(const geometry::Pose& posed) const;

    // The TCP's approach axis, in the frame `tcp` is given in.
    Eigen::Vector3d approach_of(const geometry::Pose& tcp) const;

    double metres_per_unit() const { return metres_per_unit_; }

private:
    geometry::Pose format_in_tcp_;  // the format's frame, seen from the TCP
    Eigen::Vector3d approach_;
    double metres_per_unit_ = 1.0;
};

// The registry's convention for a format; throws InputError when a user's registry dropped it.
const dataset::FormatConvention& convention_of(Format format, const dataset::Registry& registry);

using dataset::extra_number;
using dataset::parameter;
using dataset::quality_of;
using dataset::set_extra_number;
using dataset::set_parameter;

// A candidate read from another format: the gripper's type, the TCP pose, a quality, and the parameters a parallel
// jaw's description gives for the grasp and pre-grasp openings (each optional).
struct ImportedGrasp {
    geometry::Pose tcp;
    std::vector<double> dofs;
    std::optional<double> quality;
    std::optional<double> grasp_width;
    std::optional<double> pre_grasp_width;
};
dataset::Candidate imported_candidate(std::size_t index, const ImportedGrasp& grasp, const Conversion& conversion);

// Warnings said once per conversion: that writing `format` drops `what`, or that reading drops what the dataset
// standard has no place for.
void warn_dropped(Conversion& conversion, const std::filesystem::path& file, Format format, const std::string& what);
void warn_not_kept(Conversion& conversion, const std::filesystem::path& file, const std::string& what);
// A default taken for some grasps ("no quality: confidence written as 1.0"), said once with the first grasp's id.
void warn_default(Conversion& conversion, const std::filesystem::path& file, const std::string& candidate_id,
                  const std::string& what);

// A value the format must hold: `value`, or `fallback` with a warning once ("no quality (Isaac's confidence):
// written as 1").
double value_or_default(Conversion& conversion, const std::filesystem::path& file, const std::string& candidate_id,
                        std::optional<double> value, double fallback, const std::string& what);

// Text as a YAML scalar that stays text (quoted when it needs it).
std::string yaml_text(const std::string& text);

}  // namespace grasp::interop
