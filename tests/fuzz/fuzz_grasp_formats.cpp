// Other tools' grasp files (grasp convert): moveit_msgs as YAML and as JSON, a GraspIt! world, a graspnetAPI .npy and
// an Isaac grasp file (the first byte picks which, the rest is the file). Each reader must end in grasps or an
// InputError naming the file. ACRONYM's HDF5 files are fuzzed by their structure, not their bytes: see
// fuzz_acronym_structure.cpp.
#include <grasp/interop/formats.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "interop_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    using grasp::interop::Format;
    static const Format formats[] = {Format::moveit_yaml, Format::moveit_json, Format::graspit, Format::graspnet,
                                     Format::isaac_grasp};
    const Format format = formats[data[0] % std::size(formats)];
    const std::filesystem::path file = grasp::fuzz::scratch_folder() / "grasps";
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    try {
        grasp::interop::Conversion conversion{
            grasp::fuzz::interop_registry(),
            grasp::interop::gripper_of_type(grasp::fuzz::interop_registry(), data[0] % 2),
            std::nullopt,
            {}};
        grasp::interop::read_grasps(file, format, conversion);
    } catch (const grasp::InputError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
    return 0;
}
