// Other tools' grasp files (grasp convert): moveit_msgs as YAML and as JSON, a GraspIt! world, a graspnetAPI .npy and
// an Isaac grasp file (the first byte picks which, the rest is the file). Each reader must end in grasps or an
// InputError naming the file. ACRONYM's HDF5 is left out: mutated HDF5 files make libhdf5 1.10 leak inside itself
// (LeakSanitizer found 848 bytes allocated by libhdf5 alone), which is not this project's to fix; the hostile HDF5
// files are core/interop/tests/hostile_files_test.cpp's.
#include <grasp/interop/formats.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "scratch_folder.hpp"

namespace {

// The shipped registry's conventions and the parallel jaw's TCP, so that every transform runs.
const grasp::dataset::Registry& registry() {
    static const grasp::dataset::Registry loaded = [] {
        const std::filesystem::path file = grasp::fuzz::scratch_folder() / "registry.yaml";
        std::ofstream(file) << "gripper_types:\n  0: {name: generic}\n  1:\n    name: parallel_two_finger\n"
                               "    dof_joints: [finger_joint]\n"
                               "    tcp: {approach: +z, closing: +x, in_base: [0, 0, 0.19, 0, 0, 0.7071, 0.7071]}\n"
                               "formats:\n  moveit_msgs: {posed_by: gripper_base}\n"
                               "  graspit: {posed_by: gripper_base, length_unit_m: 0.001}\n"
                               "  graspnet: {posed_by: grasp_frame, approach: +x, closing: +y}\n"
                               "  isaac_grasp: {posed_by: gripper_base}\n";
        return grasp::dataset::Registry::load(file);
    }();
    return loaded;
}

}  // namespace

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
            registry(), grasp::interop::gripper_of_type(registry(), data[0] % 2), std::nullopt, {}};
        grasp::interop::read_grasps(file, format, conversion);
    } catch (const grasp::InputError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
    return 0;
}
