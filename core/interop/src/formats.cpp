#include <grasp/interop/formats.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/io.hpp>
#include <grasp/geometry/pose_json.hpp>

#include "format_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <sys/resource.h>

namespace grasp::interop {

const std::vector<FormatInfo>& formats() {
    static const std::vector<FormatInfo> all = {
        {Format::dataset, "dataset", "", "*.yaml", "this project's dataset standard (docs/domain.md)"},
        {Format::moveit_yaml, "moveit", "moveit_msgs", "*moveit*.yaml",
         "moveit_msgs/Grasp messages as ROS 2 writes them in YAML"},
        {Format::moveit_json, "moveit-json", "moveit_msgs", "*.json", "moveit_msgs/Grasp messages as JSON"},
        {Format::graspit, "graspit", "graspit", "*.xml, a folder of them", "GraspIt! world files, one per grasp"},
        {Format::acronym, "acronym", "acronym", "*.h5, *.hdf5", "ACRONYM's HDF5 grasp files"},
        {Format::graspnet, "graspnet", "graspnet", "*.npy", "graspnetAPI's 6-D grasp arrays (N x 17)"},
        {Format::isaac_grasp, "isaac", "isaac_grasp", "*isaac*.yaml, or `format: isaac_grasp` inside",
         "Isaac Sim's grasp files (format isaac_grasp 1.0)"},
    };
    return all;
}

const FormatInfo& info(Format format) {
    return *std::find_if(formats().begin(), formats().end(), [&](const FormatInfo& f) { return f.format == format; });
}

std::optional<Format> format_named(std::string_view name) {
    for (const FormatInfo& f : formats()) {
        if (name == f.name) return f.format;
    }
    return std::nullopt;
}

namespace {

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

// What an existing YAML file's top-level keys say it is, from its first 64 KiB: parsing a dataset of 10^5 candidates
// whole with yaml-cpp would take a minute and gigabytes just to learn its name.
std::optional<Format> yaml_by_content(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string head(64 * 1024, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    bool isaac = false, dataset = false, moveit = false;
    std::istringstream lines(head);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] == ' ' || line[0] == '#') continue;
        const auto key = [&](const char* name) { return line.rfind(name, 0) == 0; };
        if (key("format:")) {
            std::string value = line.substr(7);
            value.erase(std::remove_if(value.begin(), value.end(),
                                       [](char c) { return c == ' ' || c == '\'' || c == '"' || c == '\r'; }),
                        value.end());
            isaac = isaac || value == "isaac_grasp";
        }
        dataset = dataset || key("candidate_");
        moveit = moveit || key("grasps:") || key("possible_grasps:") || key("grasp_pose:") || key("- grasp_pose:");
    }
    if (isaac) return Format::isaac_grasp;
    if (dataset) return Format::dataset;
    if (moveit) return Format::moveit_yaml;
    return std::nullopt;
}

}  // namespace

std::optional<Format> guess_format(const std::filesystem::path& file, FileRole role) {
    std::error_code error;
    if (std::filesystem::is_directory(file, error)) return Format::graspit;
    const std::string extension = lower(file.extension().string());
    const std::string name = lower(file.filename().string());
    if (extension == ".npy") return Format::graspnet;
    if (extension == ".h5" || extension == ".hdf5") return Format::acronym;
    if (extension == ".xml") return Format::graspit;
    if (extension == ".json") return Format::moveit_json;
    if (extension != ".yaml" && extension != ".yml") return std::nullopt;
    if (role == FileRole::input && std::filesystem::is_regular_file(file, error)) return yaml_by_content(file);
    if (name.find("isaac") != std::string::npos) return Format::isaac_grasp;
    if (name.find("moveit") != std::string::npos) return Format::moveit_yaml;
    return Format::dataset;
}

Gripper gripper_of_type(const dataset::Registry& registry, int type) {
    const dataset::GripperType* known = registry.gripper(type);
    if (!known) {
        throw InputError(
            {{Severity::error, {}, "gripper_type", std::to_string(type) + " is not a gripper type of the registry"}});
    }
    Gripper gripper;
    gripper.type = type;
    gripper.name = known->name;
    gripper.tcp = known->tcp;
    gripper.dof_joints = known->dof_joints;
    return gripper;
}

Gripper gripper_described_by(const dataset::Registry& registry, const std::filesystem::path& description) {
    const YAML::Node root = config::load_yaml_file(description);
    const config::LocatedJson located = config::yaml_to_json(root, description);
    const nlohmann::json& json = located.json;
    const auto refuse_at = [&](const std::string& key, const std::string& message) {
        const auto at = located.locations.find("/" + key);
        throw InputError(
            {{Severity::error, at != located.locations.end() ? at->second : SourceLocation{description, 0, 0}, key,
              message}});
    };
    if (!json.is_object() || !json.contains("gripper_type") || !json["gripper_type"].is_number_integer()) {
        refuse_at("gripper_type", "a gripper description names its registry gripper_type (configs/grippers)");
    }
    Gripper gripper = gripper_of_type(registry, json["gripper_type"].get<int>());
    if (json.contains("name") && json["name"].is_string()) gripper.name = json["name"].get<std::string>();
    if (json.contains("tcp_in_base")) {
        try {
            gripper.tcp.in_base = geometry::pose_from_json(json["tcp_in_base"], "tcp_in_base");
        } catch (const geometry::PoseError& e) {
            refuse_at("tcp_in_base", e.problem() + " (expected [x, y, z, qx, qy, qz, qw], metres)");
        }
    }
    namespace types = sdk::registry;
    try {
        if (gripper.type == types::gripper::parallel_two_finger ||
            gripper.type == types::gripper::pneumatic_two_finger) {
            gripper.jaw = sdk::parallel_jaw_from_json(json);
        } else if (gripper.type == types::gripper::suction_cup) {
            const sdk::SuctionCup cup = sdk::suction_cup_from_json(json);
            gripper.parameters.assign(types::suction_cup::count, 0.0);
            gripper.parameters[types::suction_cup::cup_radius] = 0.5 * std::sqrt(cup.lip_length_m * cup.lip_width_m);
            gripper.parameters[types::suction_cup::approach_distance] = cup.approach_distance_m;
        }
    } catch (const std::invalid_argument& e) {
        throw InputError({{Severity::error, {description, 0, 0}, "", e.what()}});
    }
    return gripper;
}

namespace {

// What converting one grasp holds at its peak: the candidate with its extras, the values it was read from and the
// output's text (measured on 10^6 grasps: docs/formats.md, "Bounds").
constexpr std::uint64_t bytes_per_grasp = 4400;

// What this process may still allocate: the machine's MemAvailable, and what is left of the address-space limit
// (RLIMIT_AS less the address space already in use: a sanitizer's shadow alone maps terabytes) when one is set.
std::uint64_t memory_free_for_this_process() {
    std::uint64_t free = std::numeric_limits<std::uint64_t>::max();
    const auto kib_of = [](const char* file, const std::string& wanted) -> std::optional<std::uint64_t> {
        std::ifstream in(file);
        for (std::string line; std::getline(in, line);) {
            if (line.rfind(wanted, 0) == 0) return std::stoull(line.substr(wanted.size())) * 1024;
        }
        return std::nullopt;
    };
    if (const auto available = kib_of("/proc/meminfo", "MemAvailable:")) free = *available;
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        const std::uint64_t used = kib_of("/proc/self/status", "VmSize:").value_or(0);
        free = std::min<std::uint64_t>(free, limit.rlim_cur > used ? limit.rlim_cur - used : 0);
    }
    return free;
}

}  // namespace

void require_memory_for(const std::filesystem::path& file, const std::string& key, std::size_t grasps) {
    if (grasps > max_grasps_per_file) {
        refuse(file, key,
               "declares " + std::to_string(grasps) + " grasps, more than the " + std::to_string(max_grasps_per_file) +
                   " one file may hold");
    }
    const std::uint64_t needed = grasps * bytes_per_grasp;
    const std::uint64_t free = memory_free_for_this_process();
    if (needed > free) {
        refuse(file, key,
               "converting its " + std::to_string(grasps) + " grasps needs about " + std::to_string(needed >> 20) +
                   " MiB and this machine has " + std::to_string(free >> 20) + " MiB free");
    }
}

void refuse(const std::filesystem::path& file, const std::string& key, const std::string& message, int line) {
    throw InputError({{Severity::error, {file, line, 0}, key, message}});
}

dataset::Dataset read_grasps(const std::filesystem::path& file, Format format, Conversion& conversion) {
    switch (format) {
    case Format::dataset:
        return dataset::load_dataset(file, &conversion.warnings);
    case Format::moveit_yaml:
    case Format::moveit_json:
        return read_moveit_msgs(file, format, conversion);
    case Format::graspit:
        return read_graspit(file, conversion);
    case Format::acronym:
        return read_acronym(file, conversion);
    case Format::graspnet:
        return read_graspnet(file, conversion);
    case Format::isaac_grasp:
        return read_isaac_grasp(file, conversion);
    }
    return {};
}

void write_grasps(const std::filesystem::path& file, Format format, const dataset::Dataset& dataset,
                  Conversion& conversion) {
    switch (format) {
    case Format::dataset:
        return dataset::write_dataset(file, dataset);
    case Format::moveit_yaml:
    case Format::moveit_json:
        return write_moveit_msgs(file, format, dataset, conversion);
    case Format::graspit:
        return write_graspit(file, dataset, conversion);
    case Format::acronym:
        return write_acronym(file, dataset, conversion);
    case Format::graspnet:
        return write_graspnet(file, dataset, conversion);
    case Format::isaac_grasp:
        return write_isaac_grasp(file, dataset, conversion);
    }
}

}  // namespace grasp::interop
