// ACRONYM's HDF5 files, fuzzed by their structure. The input is a recipe, not the file: which of the paths the reader
// looks at exist, as what (a dataset, a group, a soft or external link), of which type (floats, integers, fixed or
// variable texts, a compound), of which declared shape, stored how (written, chunks never written, in an external
// file, a virtual dataset mapped from another file), holding which values. The recipe is written with libhdf5 into a
// well-formed file, and this project's reader must end in grasps or an InputError naming the file. The bytes of the
// file are not mutated: libhdf5 1.10 corrupts its own heap on some damaged files (a double free in H5F_open, found by
// fuzzing them), which no caller can guard against; this target fuzzes the checks that are this project's (links,
// external storage, declared shapes, dtypes, texts). docs/decisions/0027-hdf5-fuzzed-by-structure.md says why.
#include "interop_registry.hpp"

#include <grasp/interop/formats.hpp>

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

// The recipe's bytes, read in order; past the end every read is 0.
class Recipe {
public:
    Recipe(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    unsigned pick(unsigned choices) { return byte() % choices; }
    double number() {
        const int raw = static_cast<int8_t>(byte());
        return pick(8) == 0 ? raw * 1e300 : raw / 16.0;
    }
    std::string text(size_t limit) {
        std::string out(pick(static_cast<unsigned>(limit) + 1), '\0');
        for (char& c : out) c = static_cast<char>(byte());
        return out;
    }
    bool done() const { return at_ >= size_; }

private:
    const uint8_t* data_;
    size_t size_;
    size_t at_ = 0;
};

// What the other files hold, so that a grasp or a text read from one of them is seen.
constexpr const char* outside_marker = "OUTSIDE";
constexpr double outside_x = 777.0;

// The files an external link, external storage or a virtual dataset points to: readable, and never to be read.
void write_other_files(const std::filesystem::path& folder) {
    double transforms[16] = {1, 0, 0, outside_x, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const hsize_t dims[] = {1, 4, 4};
    for (const char* name : {"other.h5", "source.h5"}) {
        const hid_t h5 = H5Fcreate((folder / name).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t links = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_create_intermediate_group(links, 1);
        const hid_t space = H5Screate_simple(3, dims, nullptr);
        const hid_t data = H5Dcreate2(h5, "grasps/transforms", H5T_IEEE_F64LE, space, links, H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, transforms);
        H5Dclose(data);
        H5Sclose(space);
        H5Pclose(links);
        H5Fclose(h5);
    }
}

// Every path the reader opens, and their parents.
const char* const paths[] = {"grasps/transforms",
                             "grasps/qualities/flex/object_in_gripper",
                             "object/file",
                             "object/scale",
                             "gripper/type",
                             "grasps",
                             "object",
                             "grasps/qualities"};

hid_t make_type(Recipe& recipe) {
    switch (recipe.pick(8)) {
    case 0:
        return H5Tcopy(H5T_IEEE_F64LE);
    case 1:
        return H5Tcopy(H5T_IEEE_F32BE);
    case 2:
        return H5Tcopy(H5T_STD_I32LE);
    case 3:
        return H5Tcopy(H5T_STD_U8LE);
    case 4: {
        const hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, 1 + recipe.pick(64));
        return type;
    }
    case 5: {
        const hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, H5T_VARIABLE);
        return type;
    }
    case 6: {
        const hid_t type = H5Tcreate(H5T_COMPOUND, 2 * sizeof(double));
        H5Tinsert(type, "a", 0, H5T_NATIVE_DOUBLE);
        H5Tinsert(type, "b", sizeof(double), H5T_NATIVE_DOUBLE);
        return type;
    }
    default:
        return H5Tcopy(H5T_STD_I64BE);
    }
}

std::vector<hsize_t> make_shape(Recipe& recipe) {
    std::vector<hsize_t> dims(recipe.pick(4));
    for (hsize_t& d : dims) {
        const uint8_t raw = recipe.byte();
        d = raw < 240 ? raw % 9 : hsize_t{1} << (raw - 220);  // mostly small; now and then up to 2^35
    }
    return dims;
}

void write_values(Recipe& recipe, hid_t data, hid_t type, hsize_t count) {
    if (count == 0 || count > 4096) return;
    if (H5Tget_class(type) == H5T_STRING) {
        if (H5Tis_variable_str(type) > 0) {
            std::vector<std::string> texts(count);
            std::vector<const char*> pointers(count);
            for (hsize_t i = 0; i < count; ++i) {
                texts[i] = recipe.text(32);
                pointers[i] = texts[i].c_str();
            }
            H5Dwrite(data, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data());
        } else {
            std::string bytes(count * H5Tget_size(type), '\0');
            for (char& c : bytes) c = static_cast<char>(recipe.byte());
            H5Dwrite(data, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
        }
        return;
    }
    if (H5Tget_class(type) == H5T_COMPOUND) return;
    std::vector<double> values(count);
    for (double& v : values) v = recipe.number();
    H5Dwrite(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
}

void make_dataset(Recipe& recipe, hid_t file, hid_t links, const char* path, const std::filesystem::path& folder) {
    const hid_t type = make_type(recipe);
    const std::vector<hsize_t> dims = make_shape(recipe);
    const hid_t space =
        dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    const hid_t creation = H5Pcreate(H5P_DATASET_CREATE);
    hsize_t count = 1;
    for (const hsize_t d : dims) count *= d;
    bool written = true;
    switch (recipe.pick(4)) {
    case 1:  // chunked, its chunks never written
        if (!dims.empty()) {
            std::vector<hsize_t> chunk(dims.size(), 1);
            H5Pset_chunk(creation, static_cast<int>(chunk.size()), chunk.data());
            written = false;
        }
        break;
    case 2: {  // its bytes in another file
        const std::filesystem::path outside = folder / "outside.bin";
        std::ofstream(outside, std::ios::binary | std::ios::trunc) << outside_marker << recipe.text(64);
        H5Pset_external(creation, outside.c_str(), 0, H5F_UNLIMITED);
        break;
    }
    case 3:  // mapped from another file's dataset
        H5Pset_virtual(creation, space, (folder / "source.h5").c_str(), "/grasps/transforms", space);
        written = false;
        break;
    default:
        break;
    }
    const hid_t data = H5Dcreate2(file, path, type, space, links, creation, H5P_DEFAULT);
    if (data >= 0) {
        if (written) write_values(recipe, data, type, count);
        H5Dclose(data);
    }
    H5Pclose(creation);
    H5Sclose(space);
    H5Tclose(type);
}

void write_recipe(Recipe& recipe, const std::filesystem::path& file, const std::filesystem::path& folder) {
    const hid_t h5 = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (h5 < 0) std::abort();
    const hid_t links = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(links, 1);
    for (int entry = 0; entry < 8 && !recipe.done(); ++entry) {
        const char* path = paths[recipe.pick(std::size(paths))];
        if (H5Lexists(h5, path, H5P_DEFAULT) > 0) continue;
        switch (recipe.pick(5)) {
        case 0:
            H5Gclose(H5Gcreate2(h5, path, links, H5P_DEFAULT, H5P_DEFAULT));
            break;
        case 1:
            H5Lcreate_soft(paths[recipe.pick(std::size(paths))], h5, path, links, H5P_DEFAULT);
            break;
        case 2:
            H5Lcreate_external((folder / "other.h5").c_str(), path, h5, path, links, H5P_DEFAULT);
            break;
        default:
            make_dataset(recipe, h5, links, path, folder);
            break;
        }
    }
    H5Pclose(links);
    H5Fclose(h5);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // a recipe HDF5 refuses to write is not a finding
    const std::filesystem::path& folder = grasp::fuzz::scratch_folder();
    static const bool others_written = (write_other_files(folder), true);
    (void)others_written;
    const std::filesystem::path file = folder / "grasps.h5";
    Recipe recipe(data, size);
    write_recipe(recipe, file, folder);
    try {
        grasp::interop::Conversion conversion{grasp::fuzz::interop_registry(),
                                              grasp::interop::gripper_of_type(grasp::fuzz::interop_registry(), 1),
                                              std::nullopt,
                                              {}};
        const grasp::dataset::Dataset read =
            grasp::interop::read_grasps(file, grasp::interop::Format::acronym, conversion);
        for (const grasp::dataset::Candidate& candidate : read.candidates) {
            // The recipe's own numbers are within 8 m or past 10^290 m; the other files' grasp is at 777 m.
            if (std::abs(candidate.pose.position.x() - outside_x) < 1.0) {
                std::fprintf(stderr, "a grasp was read from another file\n");
                std::abort();
            }
        }
        if (conversion.object && conversion.object->file.find(outside_marker) != std::string::npos) {
            std::fprintf(stderr, "a text was read from another file\n");
            std::abort();
        }
    } catch (const grasp::InputError& e) {
        if (std::string(e.what()).find("grasps.h5") == std::string::npos) {
            std::fprintf(stderr, "the refusal does not name the file: %s\n", e.what());
            std::abort();
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
    return 0;
}
