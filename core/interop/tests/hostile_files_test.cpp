// Grasp files written to make a conversion read other files, allocate what the file never held, or mix an earlier
// run's output with this one's: each refused by name, or written whole.
#include "interop_fixture.hpp"

#include <grasp/util/diagnostic.hpp>

#include <hdf5.h>

#include <fstream>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace grasp;
using namespace grasp::interop;
using namespace grasp::interop::testing;

namespace {

// HDF5 files as a hostile writer makes them, through HDF5's own C API.
class Hdf5File {
public:
    explicit Hdf5File(const std::filesystem::path& file) :
        id_(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)) {
        links_ = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_create_intermediate_group(links_, 1);
    }
    ~Hdf5File() {
        H5Pclose(links_);
        H5Fclose(id_);
    }

    // N x 4 x 4 identity transforms, written.
    void transforms(hsize_t n) {
        std::vector<double> values(n * 16, 0.0);
        for (hsize_t i = 0; i < n; ++i) {
            for (int d = 0; d < 4; ++d) values[i * 16 + static_cast<hsize_t>(d) * 5] = 1.0;
        }
        const hsize_t dims[] = {n, 4, 4};
        const hid_t space = H5Screate_simple(3, dims, nullptr);
        const hid_t data =
            H5Dcreate2(id_, "grasps/transforms", H5T_IEEE_F64LE, space, links_, H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
        H5Dclose(data);
        H5Sclose(space);
    }

    // A dataset created with `creation` and never written.
    void declared(const char* path, hid_t type, std::vector<hsize_t> dims, hid_t creation = H5P_DEFAULT) {
        const hid_t space = dims.empty() ? H5Screate(H5S_SCALAR)
                                         : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
        H5Dclose(H5Dcreate2(id_, path, type, space, links_, creation, H5P_DEFAULT));
        H5Sclose(space);
    }

    hid_t id() const { return id_; }
    hid_t links() const { return links_; }

private:
    hid_t id_;
    hid_t links_;
};

class HostileFiles : public ::testing::Test {
protected:
    // The refusal's key and message, or "accepted".
    std::string refusal(const std::filesystem::path& input, Format from) {
        try {
            convert({input, output_, from, Format::dataset, gripper_file("robotiq_2f_85"), {}}, registry_);
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(input.filename().string()), std::string::npos)
                << "the file is named: " << e.what();
            EXPECT_FALSE(std::filesystem::exists(output_)) << "nothing written";
            const Diagnostic& d = e.diagnostics().at(0);
            return d.key + ": " + d.message;
        }
        return "accepted";
    }

    std::filesystem::path path(const std::string& name) const { return folder_.path() / name; }

    dataset::Registry registry_ = shipped_registry();
    harness::TemporaryFolder folder_;
    std::filesystem::path output_ = folder_.path() / "out.yaml";
};

const std::string secret = "the contents of a file the converter was never asked to read";

TEST_F(HostileFiles, AnAcronymTextInExternalStorageIsRefusedNotCopiedIn) {
    std::ofstream(path("secret.txt")) << secret;
    {
        Hdf5File h5(path("external.h5"));
        h5.transforms(2);
        const hid_t creation = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_external(creation, path("secret.txt").c_str(), 0, secret.size());
        const hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, secret.size());
        h5.declared("object/file", type, {}, creation);
        H5Tclose(type);
        H5Pclose(creation);
    }
    EXPECT_EQ(refusal(path("external.h5"), Format::acronym),
              "object/file: its values are stored in other files (external storage); grasp files hold their own");
}

TEST_F(HostileFiles, AnAcronymExternalLinkToAnotherFilesTransformsIsRefused) {
    { Hdf5File(path("other.h5")).transforms(3); }
    {
        Hdf5File h5(path("linked.h5"));
        H5Gclose(H5Gcreate2(h5.id(), "grasps", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
        H5Lcreate_external(path("other.h5").c_str(), "/grasps/transforms", h5.id(), "grasps/transforms", H5P_DEFAULT,
                           H5P_DEFAULT);
    }
    EXPECT_EQ(refusal(path("linked.h5"), Format::acronym),
              "grasps/transforms: an external link to another file; grasp files are read from themselves only");
}

TEST_F(HostileFiles, AnAcronymVirtualDatasetMappedFromAnotherFileIsRefused) {
    { Hdf5File(path("source.h5")).transforms(2); }
    {
        Hdf5File h5(path("virtual.h5"));
        const hsize_t dims[] = {2, 4, 4};
        const hid_t space = H5Screate_simple(3, dims, nullptr);
        const hid_t creation = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_virtual(creation, space, path("source.h5").c_str(), "/grasps/transforms", space);
        h5.declared("grasps/transforms", H5T_IEEE_F64LE, {2, 4, 4}, creation);
        H5Pclose(creation);
        H5Sclose(space);
    }
    EXPECT_EQ(refusal(path("virtual.h5"), Format::acronym),
              "grasps/transforms: a virtual dataset mapped from other files; grasp files hold their own values");
}

TEST_F(HostileFiles, AnAcronymFileThatNeverWroteItsChunksIsRefusedBeforeTheyAreAllocated) {
    {
        Hdf5File h5(path("unwritten.h5"));
        const hid_t creation = H5Pcreate(H5P_DATASET_CREATE);
        const hsize_t chunk[] = {1024, 4, 4};
        H5Pset_chunk(creation, 3, chunk);
        h5.declared("grasps/transforms", H5T_IEEE_F64LE, {9'000'000, 4, 4}, creation);
        H5Pclose(creation);
    }
    EXPECT_LT(std::filesystem::file_size(path("unwritten.h5")), 100'000u);
    EXPECT_EQ(refusal(path("unwritten.h5"), Format::acronym),
              "grasps/transforms: declares 1152000000 bytes of values and stores 0: no filter packs that tightly, so "
              "most were never written");
}

TEST_F(HostileFiles, AnAcronymTwoGigabyteFixedTextIsRefusedUnread) {
    {
        Hdf5File h5(path("long_text.h5"));
        h5.transforms(1);
        const hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, 2'000'000'000);
        h5.declared("object/file", type, {});
        H5Tclose(type);
    }
    EXPECT_EQ(refusal(path("long_text.h5"), Format::acronym), "object/file: a text longer than 4096 bytes");
}

// A .npy header and the size of its data, without the data: a sparse file, as a hostile writer leaves one.
void sparse_npy(const std::filesystem::path& file, std::size_t rows) {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", 17), }";
    header.append(63 - (10 + header.size()) % 64, ' ');
    header += '\n';
    std::string bytes("\x93NUMPY\x01\x00", 8);
    bytes += static_cast<char>(header.size() & 0xff);
    bytes += static_cast<char>(header.size() >> 8);
    bytes += header;
    std::ofstream(file, std::ios::binary) << bytes;
    std::filesystem::resize_file(file, bytes.size() + rows * 17 * 4);
}

TEST_F(HostileFiles, ASparseThreeGigabyteNpyIsRefusedByItsShapeUnread) {
    sparse_npy(path("sparse.npy"), 44'000'000);
    EXPECT_GT(std::filesystem::file_size(path("sparse.npy")), 2'990'000'000u);
    EXPECT_EQ(refusal(path("sparse.npy"), Format::graspnet),
              ": declares 44000000 grasps, more than the 10000000 one file may hold");
}

TEST_F(HostileFiles, AnNpyThatWouldNotFitInTheFreeMemoryIsRefusedBeforeItIsRead) {
    sparse_npy(path("large.npy"), 1'000'000);
    // In a child whose address space has 1 GiB left: the estimate refuses what would otherwise end in bad_alloc.
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::ifstream status("/proc/self/status");
        std::string key;
        std::uint64_t kib = 0;
        for (std::string line; std::getline(status, line);) {
            if (line.rfind("VmSize:", 0) == 0) kib = std::stoull(line.substr(7));
        }
        const rlimit limit{(kib << 10) + (1ull << 30), RLIM_INFINITY};
        setrlimit(RLIMIT_AS, &limit);
        const std::string answer = refusal(path("large.npy"), Format::graspnet);
        _exit(answer.find("grasps needs about") != std::string::npos && answer.find("MiB free") != std::string::npos
                  ? 0
                  : 1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

TEST_F(HostileFiles, AGraspitFolderWithAFifoOrALinkToADeviceAmongItsWorldsIsRefusedByName) {
    const std::filesystem::path worlds = path("worlds");
    convert({path("in.yaml"), worlds, {}, Format::graspit, {}, {}},
            (dataset::write_dataset(path("in.yaml"), known_grasps(1)), registry_));
    ASSERT_EQ(mkfifo((worlds / "candidate_1.xml").c_str(), 0600), 0);
    EXPECT_EQ(refusal(worlds, Format::graspit), ": not a regular file, among the worlds");
    std::filesystem::remove(worlds / "candidate_1.xml");
    std::filesystem::create_symlink("/dev/zero", worlds / "candidate_2.xml");
    EXPECT_EQ(refusal(worlds, Format::graspit), ": not a regular file, among the worlds");
}

std::size_t files_in(const std::filesystem::path& folder) {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(folder), {}));
}

TEST_F(HostileFiles, GraspitWorldsReplaceAnEarlierRunWholeAndNeverTheUsersOtherFiles) {
    const std::filesystem::path worlds = path("worlds");
    dataset::write_dataset(path("ten.yaml"), known_grasps(10));
    dataset::write_dataset(path("three.yaml"), known_grasps(3));
    convert({path("ten.yaml"), worlds, {}, Format::graspit, {}, {}}, registry_);
    ASSERT_EQ(files_in(worlds), 10u);
    std::filesystem::permissions(worlds, std::filesystem::perms(0750));
    convert({path("three.yaml"), worlds, {}, Format::graspit, {}, {}}, registry_);
    EXPECT_EQ(files_in(worlds), 3u) << "an earlier run's worlds would read back as grasps of this one";
    EXPECT_EQ(std::filesystem::status(worlds).permissions(), std::filesystem::perms(0750)) << "the folder's mode kept";
    EXPECT_EQ(convert({worlds, path("back.yaml"), {}, {}, {}, {}}, registry_).candidates, 3u);
    EXPECT_EQ(files_in(folder_.path()), 4u) << "no staging folder left beside it";

    std::ofstream(worlds / "notes.txt") << "the user's";
    try {
        convert({path("ten.yaml"), worlds, {}, Format::graspit, {}, {}}, registry_);
        ADD_FAILURE() << "replaced a folder holding the user's notes";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("holds notes.txt"), std::string::npos) << e.what();
    }
    EXPECT_EQ(files_in(worlds), 4u);
}

TEST_F(HostileFiles, AnOutputsFormatComesFromItsNameNotFromTheFileItReplaces) {
    dataset::write_dataset(path("in.yaml"), known_grasps(2));
    convert({path("in.yaml"), path("grasps.yaml"), {}, Format::isaac_grasp, {}, {}}, registry_);
    ASSERT_EQ(guess_format(path("grasps.yaml")), Format::isaac_grasp) << "as an input, by its content";
    const ConvertResult again = convert({path("in.yaml"), path("grasps.yaml"), {}, {}, {}, {}}, registry_);
    EXPECT_EQ(again.to, Format::dataset) << "a .yaml output is a dataset unless its name or --to says otherwise";
    EXPECT_EQ(guess_format(path("grasps.yaml")), Format::dataset);
}

}  // namespace
