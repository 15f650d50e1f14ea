// GraspIt! world files (doc/hyperlatex/data_files_worlds.tex in GraspIt!): a <graspableBody> and a <robot>, each with
// its model file and a <transform> in millimetres, `(qw qx qy qz)[x y z]`; the robot's <dofValues>. A world holds one
// hand pose, so a dataset becomes a folder of worlds, one per candidate, named by its id; the robot is posed by its
// base (palm) frame, and the grasp is the robot relative to the body.
#include "format_io.hpp"
#include "frames.hpp"

#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/candidate.hpp>
#include <grasp/util/atomic_file.hpp>
#include <grasp/util/xml_text.hpp>
#include <grasp/util/yaml_number.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace grasp::interop {

namespace {

// "(+1 0 0 0)[+8.37264e-06 +0.781957 +105.818]": a quaternion, w first, and a translation in millimetres.
std::optional<geometry::Pose> full_transform(const char* text) {
    double v[7];
    const char* at = text;
    const auto expect = [&](char c) {
        while (*at == ' ' || *at == '\t' || *at == '\n' || *at == '\r') ++at;
        if (*at != c) return false;
        ++at;
        return true;
    };
    const auto numbers = [&](double* out, int count) {
        for (int i = 0; i < count; ++i) {
            char* end = nullptr;
            out[i] = std::strtod(at, &end);
            if (end == at || !std::isfinite(out[i])) return false;
            at = end;
        }
        return true;
    };
    if (!expect('(') || !numbers(v, 4) || !expect(')') || !expect('[') || !numbers(v + 4, 3) || !expect(']')) {
        return std::nullopt;
    }
    const auto unit = geometry::unit_quaternion(Eigen::Quaterniond(v[0], v[1], v[2], v[3]));
    if (!unit) return std::nullopt;
    geometry::Pose pose;
    pose.orientation = *unit;
    pose.position = {v[4], v[5], v[6]};
    return pose;
}

std::string full_transform_text(const geometry::Pose& pose) {
    const Eigen::Quaterniond& q = pose.orientation;
    const Eigen::Vector3d& p = pose.position;
    return "(" + yaml_number(q.w()) + " " + yaml_number(q.x()) + " " + yaml_number(q.y()) + " " + yaml_number(q.z()) +
           ")[" + yaml_number(p.x()) + " " + yaml_number(p.y()) + " " + yaml_number(p.z()) + "]";
}

class WorldReader {
public:
    WorldReader(const std::filesystem::path& file, Conversion& conversion) : file_(file), conversion_(conversion) {}

    // The robot's pose relative to the body (millimetres) and its DOF values.
    std::pair<geometry::Pose, std::vector<double>> read() {
        tinyxml2::XMLDocument document;
        const std::string text = config::read_text_file(file_);
        if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
            refuse(file_, "", std::string("not well-formed XML: ") + document.ErrorStr(), document.ErrorLineNum());
        }
        const tinyxml2::XMLElement* world = document.FirstChildElement("world");
        if (!world) refuse(file_, "world", "a GraspIt! world file has a <world> element", 1);
        const tinyxml2::XMLElement* robot = world->FirstChildElement("robot");
        if (!robot) refuse(file_, "world/robot", "the world has no <robot>", world->GetLineNum());
        if (robot->NextSiblingElement("robot")) warn_not_kept(conversion_, file_, "every <robot> after the first");
        geometry::Pose body = geometry::Pose::identity();
        if (const tinyxml2::XMLElement* graspable = world->FirstChildElement("graspableBody")) {
            body = transform_of(graspable, "world/graspableBody");
            if (const tinyxml2::XMLElement* filename = graspable->FirstChildElement("filename");
                filename && filename->GetText() && !conversion_.object) {
                conversion_.object = ObjectModel{filename->GetText(), 1.0};
            }
        }
        std::vector<double> dofs;
        if (const tinyxml2::XMLElement* values = robot->FirstChildElement("dofValues"); values && values->GetText()) {
            std::istringstream in(values->GetText());
            std::string word;
            while (in >> word) {
                char* end = nullptr;
                const double value = std::strtod(word.c_str(), &end);
                if (*end != '\0' || !std::isfinite(value)) {
                    refuse(file_, "world/robot/dofValues", "'" + word + "' is not a number", values->GetLineNum());
                }
                dofs.push_back(value);
            }
        }
        for (const char* ignored : {"obstacle", "connection"}) {
            if (world->FirstChildElement(ignored))
                warn_not_kept(conversion_, file_, std::string("GraspIt!'s <") + ignored + ">");
        }
        return {body.inverse() * transform_of(robot, "world/robot"), dofs};
    }

private:
    geometry::Pose transform_of(const tinyxml2::XMLElement* element, const std::string& key) {
        const tinyxml2::XMLElement* transform = element->FirstChildElement("transform");
        if (!transform) return geometry::Pose::identity();
        const tinyxml2::XMLElement* full = transform->FirstChildElement("fullTransform");
        if (!full || transform->FirstChildElement() != transform->LastChildElement()) {
            refuse(file_, key + "/transform", "only a single <fullTransform> is read (GraspIt! saves worlds with one)",
                   transform->GetLineNum());
        }
        const auto pose = full_transform(full->GetText() ? full->GetText() : "");
        if (!pose) {
            refuse(file_, key + "/transform/fullTransform",
                   "expected (qw qx qy qz)[x y z] with a non-zero quaternion and finite numbers", full->GetLineNum());
        }
        return *pose;
    }

    const std::filesystem::path& file_;
    Conversion& conversion_;
};

// The worlds of a folder, candidates in the order of their numbers when they are named candidate_<n>.xml.
std::vector<std::filesystem::path> worlds_in(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> worlds;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().extension() != ".xml") continue;
        // Through links: a world that is a FIFO, a device or a folder is refused by name, not left out unseen.
        std::error_code error;
        const auto type = std::filesystem::status(entry.path(), error).type();
        if (type != std::filesystem::file_type::regular) {
            refuse(entry.path(), "",
                   type == std::filesystem::file_type::not_found ? "a link to nothing, among the worlds"
                                                                 : "not a regular file, among the worlds");
        }
        worlds.push_back(entry.path());
    }
    const auto number = [](const std::filesystem::path& p) {
        std::size_t index = 0;
        return dataset::parse_candidate_id(p.stem().string(), index) ? std::optional<std::size_t>(index) : std::nullopt;
    };
    std::sort(worlds.begin(), worlds.end(), [&](const auto& a, const auto& b) {
        const auto na = number(a), nb = number(b);
        if (na && nb) return *na < *nb;
        if (na || nb) return na.has_value();
        return a < b;
    });
    return worlds;
}

}  // namespace

dataset::Dataset read_graspit(const std::filesystem::path& file, Conversion& conversion) {
    std::vector<std::filesystem::path> worlds = {file};
    if (std::filesystem::is_directory(file)) {
        worlds = worlds_in(file);
        if (worlds.empty()) refuse(file, "", "a folder of GraspIt! worlds holds .xml files; this one has none");
    }
    const FormatFrame frame(convention_of(Format::graspit, conversion.registry), conversion);
    dataset::Dataset out;
    for (const std::filesystem::path& world : worlds) {
        const auto [robot_in_body, dofs] = WorldReader(world, conversion).read();
        ImportedGrasp grasp;
        grasp.tcp = frame.to_tcp(robot_in_body);
        grasp.dofs = dofs;
        out.candidates.push_back(imported_candidate(out.candidates.size(), grasp, conversion));
    }
    return out;
}

namespace {

// The worlds into `staged`; warnings name `target`, where they will be.
void write_worlds(const std::filesystem::path& staged, const std::filesystem::path& target,
                  const dataset::Dataset& dataset, Conversion& conversion) {
    const FormatFrame frame(convention_of(Format::graspit, conversion.registry), conversion);
    if (!conversion.object) {
        warn_dropped(conversion, target, Format::graspit,
                     "a grasp without its object: no --object given, so no <graspableBody>");
    }
    for (const dataset::Candidate& c : dataset.candidates) {
        std::string dofs;
        for (double value : c.dofs) dofs += (dofs.empty() ? "" : " ") + yaml_number(value);
        std::string world = "<?xml version=\"1.0\" ?>\n<world>\n";
        if (conversion.object) {
            world += "    <graspableBody>\n        <filename>" + xml_escaped(conversion.object->file) +
                     "</filename>\n        <transform>\n            <fullTransform>" +
                     full_transform_text(geometry::Pose::identity()) +
                     "</fullTransform>\n        </transform>\n    </graspableBody>\n";
        }
        world += "    <robot>\n        <filename>" + xml_escaped(conversion.gripper.name) +
                 "</filename>\n        <dofValues>" + dofs +
                 "</dofValues>\n        <transform>\n            <fullTransform>" +
                 full_transform_text(frame.from_tcp(c.pose)) +
                 "</fullTransform>\n        </transform>\n    </robot>\n</world>\n";
        write_file_atomically(staged / (c.id + ".xml"), world);
        if (!c.parent_frame_id.empty())
            warn_dropped(conversion, target, Format::graspit, "parent frames (poses are written relative to them)");
    }
    warn_dropped(conversion, target, Format::graspit, "method types, gripper parameters or qualities");
}

}  // namespace

// The worlds go into a new folder beside the target that then takes the target's place in one rename, so a reader
// finds the old worlds or the new ones, never a mix (an earlier run's 10 worlds beside this run's 3). What is
// replaced must be an earlier run's output, a folder of worlds only: anything else there is the user's.
void write_graspit(const std::filesystem::path& requested, const dataset::Dataset& dataset, Conversion& conversion) {
    std::error_code error;
    // A link to a folder is followed: the folder it names is replaced and the link stays.
    const std::filesystem::path folder =
        std::filesystem::is_symlink(requested, error) ? std::filesystem::weakly_canonical(requested, error) : requested;
    const auto existing = std::filesystem::symlink_status(folder, error).type();
    if (existing != std::filesystem::file_type::not_found && existing != std::filesystem::file_type::directory) {
        refuse(folder, "", "GraspIt! worlds are written one per candidate into a folder, and this is not one");
    }
    if (existing == std::filesystem::file_type::directory) {
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            if (!entry.is_regular_file(error) || entry.is_symlink(error) || entry.path().extension() != ".xml") {
                refuse(folder, "",
                       "holds " + entry.path().filename().string() +
                           ", which is not a world an earlier conversion wrote; give an empty or new folder");
            }
        }
    }
    write_folder_atomically(
        folder, [&](const std::filesystem::path& staged) { write_worlds(staged, requested, dataset, conversion); });
}

}  // namespace grasp::interop
