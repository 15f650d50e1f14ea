// ACRONYM's HDF5 grasp files (NVlabs/acronym, acronym_tools/acronym.py): grasps/transforms (N x 4 x 4, the gripper's
// base frame in the object's mesh frame, metres), grasps/qualities/flex/object_in_gripper (1 held, 0 dropped in
// simulation), object/file and object/scale (the scale the grasps were made at), gripper/type. Written through an
// in-memory HDF5 file whose image goes to disk atomically, like every file this project writes.
#include "format_io.hpp"
#include "frames.hpp"

#include <grasp/util/atomic_file.hpp>

#include <hdf5.h>

#include <cstring>
#include <functional>
#include <numeric>
#include <memory>

namespace grasp::interop {

namespace {

constexpr const char* transforms_path = "grasps/transforms";
constexpr const char* success_path = "grasps/qualities/flex/object_in_gripper";
// HDF5 declares a dataset's shape apart from its bytes (chunks may be compressed or never written), so neither the
// file's size nor the shape bounds what a read allocates. A shape is refused above the transforms of the most grasps a
// file may hold, and above what its stored bytes can expand to: deflate, HDF5's strongest standard filter, packs at
// most about 1032:1, so a dataset that declares more than that ratio over its storage holds chunks never written.
constexpr hsize_t max_values = 16 * max_grasps_per_file;
constexpr hsize_t max_expansion = 1100;
constexpr hsize_t max_text_bytes = 4096;  // a mesh path or a gripper's name
// An HDF5 identifier closed with its own close function when it goes out of scope.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (id_ >= 0) close_(id_);
    }
    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack to stderr by default; this project reports errors itself, naming file and dataset.
void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

class AcronymReader {
public:
    AcronymReader(const std::filesystem::path& file) :
        file_(file), h5_(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose) {
        if (!h5_.valid()) refuse(file_, "", "not an HDF5 file HDF5 can open");
    }

    // Whether the path names something, refusing every link on it that is not a hard link: an external link reads
    // another file (any the user can read) into the output, and a soft link can lead through one.
    bool has(const char* path) const {
        const std::string whole(path);
        for (std::size_t slash = whole.find('/');; slash = whole.find('/', slash + 1)) {
            const std::string prefix = whole.substr(0, slash);
            if (H5Lexists(h5_.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
            H5L_info_t link{};
            if (H5Lget_info(h5_.get(), prefix.c_str(), &link, H5P_DEFAULT) < 0 || link.type != H5L_TYPE_HARD) {
                refuse(file_, prefix,
                       link.type == H5L_TYPE_EXTERNAL ? "an external link to another file; grasp files are read "
                                                        "from themselves only"
                                                      : "a soft or user-defined link; grasp files are read through "
                                                        "hard links only");
            }
            if (slash == std::string::npos) return true;
        }
    }

    std::vector<hsize_t> shape(const char* path) const { return numbers_shape(open(path), path); }

    // A dataset of doubles (HDF5 converts float32 and integers).
    std::vector<double> doubles(const char* path) const {
        const Handle data = open(path);
        const std::vector<hsize_t> dims = numbers_shape(data, path);
        const hsize_t count = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
        std::vector<double> values(count);
        if (count > 0 && H5Dread(data.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
            refuse(file_, path, "the values cannot be read");
        }
        return values;
    }

    std::string text(const char* path) const {
        const Handle data = open(path);
        const Handle type(H5Dget_type(data.get()), H5Tclose);
        if (H5Tget_class(type.get()) != H5T_STRING) refuse(file_, path, "expected text");
        const Handle space(H5Dget_space(data.get()), H5Sclose);
        if (H5Sget_simple_extent_npoints(space.get()) != 1) refuse(file_, path, "expected one text");
        const std::string too_long = "a text longer than " + std::to_string(max_text_bytes) + " bytes";
        // Read in the file's own character set: HDF5 converts no text between ASCII and UTF-8 (h5py writes UTF-8).
        const Handle memory(H5Tcopy(type.get()), H5Tclose);
        std::string out;
        if (H5Tis_variable_str(type.get()) > 0) {
            char* value = nullptr;
            if (H5Dread(data.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0 || !value) {
                if (value) H5free_memory(value);  // a read that failed part way may have allocated it
                refuse(file_, path, "the text cannot be read");
            }
            out.assign(value, strnlen(value, max_text_bytes + 1));
            H5free_memory(value);
            if (out.size() > max_text_bytes) refuse(file_, path, too_long);
        } else {
            if (H5Tget_size(type.get()) > max_text_bytes) refuse(file_, path, too_long);
            require_stored(data, path, H5Tget_size(type.get()));
            out.assign(H5Tget_size(type.get()), '\0');
            if (H5Dread(data.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
                refuse(file_, path, "the text cannot be read");
            }
            out.resize(std::min(out.size(), out.find('\0')));
        }
        return out;
    }

private:
    // The shape of a dataset of numbers, refused when it declares more than a grasp file holds or its storage has.
    std::vector<hsize_t> numbers_shape(const Handle& data, const char* path) const {
        const Handle type(H5Dget_type(data.get()), H5Tclose);
        const H5T_class_t kind = H5Tget_class(type.get());
        if (kind != H5T_FLOAT && kind != H5T_INTEGER) refuse(file_, path, "expected numbers");
        const Handle space(H5Dget_space(data.get()), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space.get());
        if (rank < 0) refuse(file_, path, "the dataset's shape cannot be read");
        std::vector<hsize_t> dims(static_cast<std::size_t>(rank), 0);
        H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
        hsize_t count = 1;
        for (hsize_t d : dims) {
            if (d != 0 && count > max_values / d) {
                refuse(file_, path,
                       "declares more than " + std::to_string(max_values) + " numbers, more than any grasp file holds");
            }
            count *= d;
        }
        require_stored(data, path, count * H5Tget_size(type.get()));
        return dims;
    }

    // A dataset whose bytes are in this file: external storage (raw data in other files, H5Pset_external) and
    // virtual datasets (mapped from other files) would copy any file the user can read into the output.
    Handle open(const char* path) const {
        if (!has(path)) refuse(file_, path, "no such dataset");
        Handle data(H5Dopen2(h5_.get(), path, H5P_DEFAULT), H5Dclose);
        if (!data.valid()) refuse(file_, path, "no such dataset");
        const Handle creation(H5Dget_create_plist(data.get()), H5Pclose);
        if (!creation.valid()) refuse(file_, path, "the dataset's storage cannot be read");
        if (H5Pget_external_count(creation.get()) != 0) {
            refuse(file_, path, "its values are stored in other files (external storage); grasp files hold their own");
        }
        if (H5Pget_layout(creation.get()) == H5D_VIRTUAL) {
            refuse(file_, path, "a virtual dataset mapped from other files; grasp files hold their own values");
        }
        return data;
    }

    void require_stored(const Handle& data, const char* path, hsize_t declared_bytes) const {
        const hsize_t stored = H5Dget_storage_size(data.get());
        if (declared_bytes > max_text_bytes && declared_bytes / max_expansion > stored) {
            refuse(file_, path,
                   "declares " + std::to_string(declared_bytes) + " bytes of values and stores " +
                       std::to_string(stored) + ": no filter packs that tightly, so most were never written");
        }
    }

    const std::filesystem::path& file_;
    Handle h5_;
};

class AcronymWriter {
public:
    explicit AcronymWriter(const std::filesystem::path& file) :
        file_(file),
        access_(H5Pcreate(H5P_FILE_ACCESS), H5Pclose),
        links_(H5Pcreate(H5P_LINK_CREATE), H5Pclose),
        h5_((H5Pset_fapl_core(access_.get(), 1 << 20, 0), H5Pset_create_intermediate_group(links_.get(), 1),
             H5Fcreate(file.filename().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access_.get())),
            H5Fclose) {
        if (!h5_.valid()) refuse(file_, "", "HDF5 could not make a file in memory");
    }

    void doubles(const char* path, const std::vector<hsize_t>& dims, const std::vector<double>& values) {
        const Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                                        : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                           H5Sclose);
        const Handle data(
            H5Dcreate2(h5_.get(), path, H5T_IEEE_F64LE, space.get(), links_.get(), H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        if (!data.valid() || (!values.empty() && H5Dwrite(data.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                                          values.data()) < 0)) {
            refuse(file_, path, "HDF5 could not write the dataset");
        }
    }

    // A fixed-length string, which h5py reads as bytes, as acronym.py's .decode() expects.
    void text(const char* path, const std::string& value) {
        const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1));
        H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
        const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        const Handle data(H5Dcreate2(h5_.get(), path, type.get(), space.get(), links_.get(), H5P_DEFAULT, H5P_DEFAULT),
                          H5Dclose);
        std::string padded = value;
        padded.resize(std::max<std::size_t>(value.size(), 1), '\0');
        if (!data.valid() || H5Dwrite(data.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data()) < 0) {
            refuse(file_, path, "HDF5 could not write the text");
        }
    }

    std::string image() {
        H5Fflush(h5_.get(), H5F_SCOPE_GLOBAL);
        const ssize_t size = H5Fget_file_image(h5_.get(), nullptr, 0);
        if (size < 0) refuse(file_, "", "HDF5 could not give the file's bytes");
        std::string bytes(static_cast<std::size_t>(size), '\0');
        H5Fget_file_image(h5_.get(), bytes.data(), bytes.size());
        return bytes;
    }

private:
    const std::filesystem::path& file_;
    Handle access_;
    Handle links_;
    Handle h5_;
};

}  // namespace

dataset::Dataset read_acronym(const std::filesystem::path& file, Conversion& conversion) {
    quiet_hdf5();
    const AcronymReader h5(file);
    if (!h5.has(transforms_path)) refuse(file, transforms_path, "an ACRONYM grasp file has this dataset");
    const std::vector<hsize_t> dims = h5.shape(transforms_path);
    if (dims.size() != 3 || dims[1] != 4 || dims[2] != 4)
        refuse(file, transforms_path, "expected N x 4 x 4 transforms");
    require_memory_for(file, transforms_path, dims[0]);
    const std::vector<double> transforms = h5.doubles(transforms_path);
    std::vector<double> success;
    if (h5.has(success_path)) {
        success = h5.doubles(success_path);
        if (success.size() != dims[0]) refuse(file, success_path, "expected one label per transform");
    }
    if (h5.has("object/file") && !conversion.object) {
        conversion.object = ObjectModel{h5.text("object/file"), 1.0};
        if (h5.has("object/scale")) {
            const std::vector<double> scale = h5.doubles("object/scale");
            if (scale.size() == 1) conversion.object->scale = scale[0];
        }
    }
    const FormatFrame frame(convention_of(Format::acronym, conversion.registry), conversion);
    if (conversion.gripper.jaw) {
        conversion.warnings.push_back({Severity::warning,
                                       {file, 0, 0},
                                       "",
                                       "ACRONYM files hold no opening per grasp: each grasp opens to the gripper's "
                                       "whole stroke and closes from there"});
    }
    dataset::Dataset out;
    for (std::size_t n = 0; n < dims[0]; ++n) {
        Eigen::Matrix4d t;
        for (int i = 0; i < 16; ++i) t(i / 4, i % 4) = transforms[n * 16 + static_cast<std::size_t>(i)];
        const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
        const std::string key = std::string(transforms_path) + "/" + std::to_string(n);
        if (!t.allFinite() || (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || r.determinant() < 0 ||
            t.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
            refuse(file, key, "not a rigid transform (orthonormal rotation, last row 0 0 0 1)");
        }
        geometry::Pose posed;
        posed.orientation = Eigen::Quaterniond(r).normalized();
        posed.position = t.topRightCorner<3, 1>();
        ImportedGrasp grasp;
        grasp.tcp = frame.to_tcp(posed);
        if (conversion.gripper.jaw) grasp.grasp_width = conversion.gripper.jaw->stroke_max_m;
        dataset::Candidate c = imported_candidate(n, grasp, conversion);
        if (!success.empty()) set_extra_number(c, "object_in_gripper", success[n]);
        out.candidates.push_back(std::move(c));
    }
    return out;
}

void write_acronym(const std::filesystem::path& file, const dataset::Dataset& dataset, Conversion& conversion) {
    quiet_hdf5();
    const FormatFrame frame(convention_of(Format::acronym, conversion.registry), conversion);
    const hsize_t n = dataset.candidates.size();
    std::vector<double> transforms;
    std::vector<double> success;
    transforms.reserve(n * 16);
    bool labelled = true;
    for (const dataset::Candidate& c : dataset.candidates) {
        const Eigen::Matrix4d t = frame.from_tcp(c.pose).isometry().matrix();
        for (int i = 0; i < 16; ++i) transforms.push_back(t(i / 4, i % 4));
        const std::optional<double> held = extra_number(c, "object_in_gripper");
        labelled = labelled && held.has_value();
        success.push_back(held.value_or(1.0));
        if (!c.parent_frame_id.empty())
            warn_dropped(conversion, file, Format::acronym, "parent frames (poses are written relative to them)");
    }
    if (!labelled) {
        conversion.warnings.push_back({Severity::warning,
                                       {file, 0, 0},
                                       success_path,
                                       "grasps without a simulated outcome (object_in_gripper) are labelled 1, held; "
                                       "grasp evaluate measures them"});
    }
    AcronymWriter h5(file);
    h5.doubles(transforms_path, {n, 4, 4}, transforms);
    h5.doubles(success_path, {n}, success);
    h5.text("gripper/type", conversion.gripper.name);
    if (conversion.object) {
        h5.text("object/file", conversion.object->file);
        h5.doubles("object/scale", {}, {conversion.object->scale});
    } else {
        warn_dropped(conversion, file, Format::acronym,
                     "grasps without their object: no --object given, so no object/file");
    }
    warn_dropped(conversion, file, Format::acronym, "method types, gripper parameters, DOFs or qualities");
    write_file_atomically(file, h5.image());
}

}  // namespace grasp::interop
