// Scene files through PCL and assimp: what each reads, and a clear refusal naming the file for each way a file can be
// wrong. The files are written here by hand, in the formats' own text forms, not by the libraries being tested.
#include <grasp/scene/scene_files.hpp>

#include <grasp/util/diagnostic.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

namespace {

namespace fs = std::filesystem;
using namespace grasp;

std::string refusal(const std::function<void()>& read) {
    try {
        read();
    } catch (const InputError& e) {
        return e.diagnostics().front().to_string();
    }
    return "read";
}

fs::path write(const harness::TemporaryFolder& folder, const std::string& name, const std::string& text) {
    const fs::path file = folder.path() / name;
    std::ofstream(file) << text;
    return file;
}

std::string ascii_pcd(const std::vector<std::string>& points) {
    std::string text = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                       std::to_string(points.size()) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
                       std::to_string(points.size()) + "\nDATA ascii\n";
    for (const std::string& p : points) text += p + "\n";
    return text;
}

// A unit square in the z = 0 plane, as two triangles.
const std::string square_obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";

TEST(SceneFiles, ACloudKeepsItsFinitePointsAndItsFrame) {
    harness::TemporaryFolder folder;
    const auto file = write(folder, "cloud.pcd", ascii_pcd({"0.1 0.2 0.3", "nan nan nan", "1 2 3"}));
    const scene::PointCloud cloud = scene::read_point_cloud(file, "camera");
    EXPECT_EQ(cloud.xyz, (std::vector<float>{0.1f, 0.2f, 0.3f, 1.f, 2.f, 3.f}));
    EXPECT_EQ(cloud.frame, "camera");
    EXPECT_EQ(cloud.view().count, 2u);
    const auto ply = write(folder, "cloud.ply",
                           "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                           "property float z\nend_header\n0 0 1\n4 5 6\n");
    EXPECT_EQ(scene::read_point_cloud(ply).xyz, (std::vector<float>{0.f, 0.f, 1.f, 4.f, 5.f, 6.f}));
}

TEST(SceneFiles, EachBadCloudIsRefusedNamingTheFile) {
    harness::TemporaryFolder folder;
    const fs::path dir = folder.path();
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(dir / "absent.pcd"); }),
              (dir / "absent.pcd").string() + ": error: cannot open the file");
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(dir); }), dir.string() + ": error: cannot open the file");
    const auto xyz = write(folder, "cloud.xyz", "0 0 0\n");
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(xyz); }),
              xyz.string() + ": error: a point cloud is a .pcd or .ply file");
    // Found here: PCL 1.13 segfaulted on this one.
    const auto garbage = write(folder, "garbage.pcd", "not a point cloud\n");
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(garbage); }),
              garbage.string() + ": error: not a PCD file (its header has no DATA line)");
    const auto no_z = write(folder, "no_z.pcd", "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n0 0\n");
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(no_z); }),
              no_z.string() + ": error: the PCD file has no x, y and z fields");
    std::string truncated = ascii_pcd({"0 0 0", "1 1 1", "2 2 2"});
    truncated.resize(truncated.size() - 12);  // the header promises three points; one and a half are there
    const auto short_file = write(folder, "short.pcd", truncated);
    EXPECT_NE(refusal([&] { scene::read_point_cloud(short_file); }), "read");
    const auto bad_ply = write(folder, "garbage.ply", "ply\nnot a header\n");
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(bad_ply); }),
              bad_ply.string() + ": error: PCL could not read the point cloud");
    const auto nans = write(folder, "nans.pcd", ascii_pcd({"nan nan nan", "inf 0 0"}));
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(nans); }),
              nans.string() + ": error: the point cloud has no finite point");
    const auto empty = write(folder, "empty.pcd", ascii_pcd({}));
    EXPECT_EQ(refusal([&] { scene::read_point_cloud(empty); }),
              empty.string() + ": error: the point cloud has no point");
}

TEST(SceneFiles, AModelIsScaledToMetres) {
    harness::TemporaryFolder folder;
    const auto file = write(folder, "square.obj", square_obj);
    const scene::Mesh metres = scene::read_mesh(file);
    ASSERT_EQ(metres.triangles.size(), 6u);
    const scene::Mesh millimetres = scene::read_mesh(file, 0.001);
    ASSERT_EQ(millimetres.vertices.size(), metres.vertices.size());
    float largest = 0.f;
    for (std::size_t i = 0; i < metres.vertices.size(); ++i) {
        EXPECT_FLOAT_EQ(millimetres.vertices[i], 0.001f * metres.vertices[i]);
        largest = std::max(largest, metres.vertices[i]);
    }
    EXPECT_FLOAT_EQ(largest, 1.f);
    EXPECT_EQ(metres.view().triangle_count, 2u);
    EXPECT_EQ(metres.source, file.string());
}

TEST(SceneFiles, EachBadModelIsRefusedNamingTheFile) {
    harness::TemporaryFolder folder;
    const fs::path dir = folder.path();
    EXPECT_EQ(refusal([&] { scene::read_mesh(dir / "absent.stl"); }),
              (dir / "absent.stl").string() + ": error: cannot open the file");
    const auto square = write(folder, "square.obj", square_obj);
    for (const double scale :
         {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        EXPECT_EQ(refusal([&] { scene::read_mesh(square, scale); }),
                  square.string() + ": error: the model scale must be positive")
            << scale;
    }
    const auto garbage = write(folder, "garbage.stl", "\x01\x02 not a model");
    EXPECT_EQ(refusal([&] { scene::read_mesh(garbage); }).rfind(garbage.string() + ": error: assimp could not read", 0),
              0u);
    const auto points_only = write(folder, "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    const std::string no_triangles = refusal([&] { scene::read_mesh(points_only); });
    EXPECT_TRUE(no_triangles == points_only.string() + ": error: the model has no triangles" ||
                no_triangles.rfind(points_only.string() + ": error: assimp could not read", 0) == 0)
        << no_triangles;
    const auto lines_only = write(folder, "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
    EXPECT_EQ(refusal([&] { scene::read_mesh(lines_only); }),
              lines_only.string() + ": error: the model has no triangles");
}

}  // namespace
