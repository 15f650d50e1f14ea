#include <grasp/interop/formats.hpp>

#include <grasp/dataset/io.hpp>
#include <grasp/util/atomic_file.hpp>

#include "format_io.hpp"

#include <algorithm>

namespace grasp::interop {

namespace {

Format format_of(const std::optional<Format>& given, const std::filesystem::path& file, FileRole role) {
    if (given) return *given;
    if (const auto guessed = guess_format(file, role)) return *guessed;
    const char* option = role == FileRole::input ? "--from" : "--to";
    std::string names;
    for (const FormatInfo& f : formats()) names += (names.empty() ? "" : ", ") + std::string(f.name);
    refuse(file, "", std::string("cannot tell the format from the file; name it with ") + option + " (" + names + ")");
}

// The gripper of a dataset's candidates: their type, when they agree.
Gripper gripper_of_dataset(const dataset::Dataset& dataset, const dataset::Registry& registry,
                           std::vector<Diagnostic>& warnings) {
    const int type = dataset.candidates.empty() ? 0 : dataset.candidates.front().gripper_type;
    for (const dataset::Candidate& c : dataset.candidates) {
        if (c.gripper_type != type) {
            warnings.push_back({Severity::warning, c.source.location(), c.id + "/gripper/type",
                                "the candidates are for different gripper types; conversions follow gripper type " +
                                    std::to_string(type) + ", the first candidate's"});
            break;
        }
    }
    return gripper_of_type(registry, type);
}

// The readers bound what a file declares before they read it; what still runs out (other processes took the memory
// meanwhile) is reported against the file, not as a bare std::bad_alloc.
dataset::Dataset read_within_memory(const std::filesystem::path& file, Format format, Conversion& conversion) {
    try {
        return read_grasps(file, format, conversion);
    } catch (const std::bad_alloc&) {
        refuse(file, "", "ran out of memory while reading it");
    }
}

}  // namespace

ConvertResult convert(const ConvertRequest& request, const dataset::Registry& registry) {
    ConvertResult result;
    result.from = format_of(request.from, request.input, FileRole::input);
    result.to = format_of(request.to, request.output, FileRole::output);
    if (is_same_file(request.input, request.output)) {
        refuse(request.output, "", "the output is the input: converting would overwrite what it reads");
    }
    Conversion conversion{registry, {}, request.object, {}};
    if (request.gripper) {
        conversion.gripper = gripper_described_by(registry, *request.gripper);
    } else if (result.from != Format::dataset) {
        conversion.gripper = gripper_of_type(registry, sdk::registry::gripper::generic);
        conversion.warnings.push_back({Severity::warning,
                                       {request.input, 0, 0},
                                       "",
                                       std::string(info(result.from).name) +
                                           " files do not say which gripper: the grasps get gripper type 0 (generic) "
                                           "and no parameters; give --gripper with its description"});
    }
    const dataset::Dataset grasps = read_within_memory(request.input, result.from, conversion);
    if (!request.gripper && result.from == Format::dataset) {
        conversion.gripper = gripper_of_dataset(grasps, registry, conversion.warnings);
    }
    const auto other_type = std::find_if(grasps.candidates.begin(), grasps.candidates.end(),
                                         [&](const auto& c) { return c.gripper_type != conversion.gripper.type; });
    if (request.gripper && other_type != grasps.candidates.end()) {
        conversion.warnings.push_back(
            {Severity::warning, other_type->source.location(), other_type->id + "/gripper/type",
             "gripper type " + std::to_string(other_type->gripper_type) + ", but --gripper " +
                 request.gripper->filename().string() + " is type " + std::to_string(conversion.gripper.type) +
                 ": its TCP is used for every grasp"});
    }
    write_grasps(request.output, result.to, grasps, conversion);
    result.candidates = grasps.candidates.size();
    result.warnings = std::move(conversion.warnings);
    return result;
}

}  // namespace grasp::interop
