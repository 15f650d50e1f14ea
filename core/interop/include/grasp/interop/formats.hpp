// Other tools' grasp files, read into and written from the dataset standard (docs/formats.md): moveit_msgs/Grasp
// (YAML or JSON), GraspIt! worlds, ACRONYM HDF5, graspnetAPI 6-D arrays (.npy) and Isaac Sim's grasp YAML. How each
// format poses a gripper is the registry's (its `formats` section); where a gripper's TCP lies in its base frame is
// the gripper type's (`tcp`) or its description's (`tcp_in_base`). What a format cannot hold is named in a warning.
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/dataset/registry.hpp>
#include <grasp/sdk/parallel_jaw.hpp>
#include <grasp/sdk/suction_cup.hpp>
#include <grasp/util/diagnostic.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace grasp::interop {

enum class Format { dataset, moveit_yaml, moveit_json, graspit, acronym, graspnet, isaac_grasp };

struct FormatInfo {
    Format format;
    const char* name;        // as --from and --to take it
    const char* convention;  // its entry in the registry's formats ("" for the dataset standard)
    const char* files;       // the file names it is guessed from
    const char* summary;
};

const std::vector<FormatInfo>& formats();
const FormatInfo& info(Format format);
std::optional<Format> format_named(std::string_view name);
// An input's format comes from its name and, for a YAML file, its first keys (an Isaac grasp file says so; a dataset
// has candidate_ entries); an output's from its name alone, since what an old file at that path holds is about to go.
enum class FileRole { input, output };
// nullopt when nothing tells.
std::optional<Format> guess_format(const std::filesystem::path& file, FileRole role = FileRole::input);

// The gripper the grasps are for, as far as conversion needs it.
struct Gripper {
    int type = 0;                         // the registry's gripper type of grasps read from other formats
    std::string name;                     // ACRONYM's gripper/type, GraspIt!'s robot
    dataset::TcpFrame tcp;                // approach and closing axes; in_base unknown is the base itself, warned
    std::vector<std::string> dof_joints;  // the URDF joints the DOFs set, in order
    std::optional<sdk::ParallelJaw> jaw;  // openings to finger joints and the parameters of a parallel jaw
    std::vector<double> parameters;       // the gripper parameters of any other described gripper (a suction cup)
};

// The gripper of gripper type `type` (the registry's), or the one a description file names (configs/grippers), whose
// gripper_type and tcp_in_base then win. Throws InputError naming the file and key.
Gripper gripper_of_type(const dataset::Registry& registry, int type);
Gripper gripper_described_by(const dataset::Registry& registry, const std::filesystem::path& description);

// The object the grasps hold, for the formats that name it.
struct ObjectModel {
    std::string file;  // as the format writes it (relative paths are kept as they are)
    double scale = 1.0;
};

struct Conversion {
    const dataset::Registry& registry;
    Gripper gripper;
    std::optional<ObjectModel> object;
    std::vector<Diagnostic> warnings;  // what a format could not hold, and defaults that were assumed
};

// Reads `file` in `format`; throws InputError naming the file, the key (or XML element, HDF5 dataset) and the line
// where the format has lines. The object a file names is kept in conversion.object when none was given.
dataset::Dataset read_grasps(const std::filesystem::path& file, Format format, Conversion& conversion);

// Writes `dataset` to `file` in `format`, atomically (a GraspIt! world per candidate into the folder `file`).
void write_grasps(const std::filesystem::path& file, Format format, const dataset::Dataset& dataset,
                  Conversion& conversion);

// `grasp convert`: reads `input` and writes `output`, each in the format given or guessed from the file. The gripper
// is the description's when one is given, else the dataset's own gripper type (or the registry's generic type for
// another tool's file, which says nothing of the gripper). Throws InputError for bad input, an output that is the
// input, or a format that cannot be guessed; nothing is written then.
struct ConvertRequest {
    std::filesystem::path input;
    std::filesystem::path output;
    std::optional<Format> from;
    std::optional<Format> to;
    std::optional<std::filesystem::path> gripper;  // a gripper description (configs/grippers)
    std::optional<ObjectModel> object;             // --object and --scale
};

struct ConvertResult {
    Format from = Format::dataset;
    Format to = Format::dataset;
    std::size_t candidates = 0;
    std::vector<Diagnostic> warnings;
};

ConvertResult convert(const ConvertRequest& request, const dataset::Registry& registry);

}  // namespace grasp::interop
