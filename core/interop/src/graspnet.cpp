// graspnetAPI's 6-D grasps: an N x 17 array of [score, width, height, depth, rotation (3 x 3, row-major),
// translation (3), object id] per grasp, metres, in a grasp frame whose first axis approaches and second closes
// (graspnetAPI/grasp.py). Its height and depth describe graspnetAPI's drawn gripper, not ours: kept in extras so that
// a round trip keeps them, and graspnetAPI's defaults (0.02 m) when a dataset has none.
#include "format_io.hpp"
#include "frames.hpp"
#include "npy.hpp"

#include <grasp/util/atomic_file.hpp>
#include <grasp/util/yaml_number.hpp>

namespace grasp::interop {

namespace {

constexpr std::size_t columns = 17;
constexpr double default_height_m = 0.02;
constexpr double default_depth_m = 0.02;

enum Column : std::size_t { score, width, height, depth, rotation, translation = 13, object_id = 16 };

}  // namespace

dataset::Dataset read_graspnet(const std::filesystem::path& file, Conversion& conversion) {
    const NpyHeader header = read_npy_header(file);
    if (header.columns != columns) {
        refuse(file, "", "a graspnetAPI grasp array has 17 columns, this one " + std::to_string(header.columns));
    }
    require_memory_for(file, "", header.rows);
    const Matrix grasps = read_npy_values(file, header);
    if (grasps.from_float32) {
        conversion.warnings.push_back(
            {Severity::warning, {file, 0, 0}, "", "the array holds float32: values carry 7 significant digits"});
    }
    const FormatFrame frame(convention_of(Format::graspnet, conversion.registry), conversion);
    dataset::Dataset out;
    for (std::size_t row = 0; row < grasps.rows; ++row) {
        Eigen::Matrix3d r;
        for (std::size_t i = 0; i < 9; ++i)
            r(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = grasps.at(row, rotation + i);
        const std::string key = "row " + std::to_string(row);
        if (!r.allFinite() || (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-3 || r.determinant() < 0) {
            refuse(file, key, "the rotation is not a rotation matrix (orthonormal, determinant +1)");
        }
        geometry::Pose posed;
        posed.orientation = Eigen::Quaterniond(r).normalized();
        posed.position = {grasps.at(row, translation), grasps.at(row, translation + 1),
                          grasps.at(row, translation + 2)};
        if (!posed.position.allFinite()) refuse(file, key, "the translation is not finite");
        ImportedGrasp grasp;
        grasp.tcp = frame.to_tcp(posed);
        grasp.quality = grasps.at(row, score);
        grasp.grasp_width = grasps.at(row, width);
        dataset::Candidate c = imported_candidate(out.candidates.size(), grasp, conversion);
        set_extra_number(c, "graspnet_height", grasps.at(row, height));
        set_extra_number(c, "graspnet_depth", grasps.at(row, depth));
        set_extra_number(c, "graspnet_object_id", grasps.at(row, object_id));
        out.candidates.push_back(std::move(c));
    }
    return out;
}

void write_graspnet(const std::filesystem::path& file, const dataset::Dataset& dataset, Conversion& conversion) {
    const FormatFrame frame(convention_of(Format::graspnet, conversion.registry), conversion);
    Matrix grasps;
    grasps.rows = dataset.candidates.size();
    grasps.columns = columns;
    grasps.values.reserve(grasps.rows * columns);
    for (const dataset::Candidate& c : dataset.candidates) {
        const auto given = [&](std::optional<double> value, double fallback, const std::string& what) {
            return value_or_default(conversion, file, c.id, value, fallback, what);
        };
        const geometry::Pose posed = frame.from_tcp(c.pose);
        const Eigen::Matrix3d r = posed.orientation.toRotationMatrix();
        grasps.values.push_back(given(quality_of(c), 1.0, "quality (graspnet's score)"));
        grasps.values.push_back(given(parameter(c, conversion.registry, "grasp_width"), 0.0, "grasp_width"));
        grasps.values.push_back(extra_number(c, "graspnet_height").value_or(default_height_m));
        grasps.values.push_back(extra_number(c, "graspnet_depth").value_or(default_depth_m));
        for (int i = 0; i < 9; ++i) grasps.values.push_back(r(i / 3, i % 3));
        for (int i = 0; i < 3; ++i) grasps.values.push_back(posed.position[i]);
        grasps.values.push_back(extra_number(c, "graspnet_object_id").value_or(-1.0));
        if (!c.parent_frame_id.empty()) {
            warn_dropped(conversion, file, Format::graspnet, "parent frames (poses are written relative to them)");
        }
    }
    warn_dropped(conversion, file, Format::graspnet, "method types, gripper parameters but the grasp width, or DOFs");
    write_file_atomically(file, npy_bytes(grasps));
}

}  // namespace grasp::interop
