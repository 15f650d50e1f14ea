// Scene inputs read from files for a selection request: a point cloud (PCD or PLY, through PCL) and an object
// model (PLY, STL, OBJ, COLLADA ..., through assimp), held in the layouts the ABI's views borrow.
#pragma once

#include <grasp/plugin_api/views.h>

#include <filesystem>
#include <string>
#include <vector>

namespace grasp::scene {

struct PointCloud {
    std::vector<float> xyz;  // finite points only
    std::string frame;       // "" is the world
    grasp_point_cloud_view view() const {
        return {xyz.data(), xyz.size() / 3, 3 * sizeof(float), nullptr, 0, frame.c_str()};
    }
};

struct Mesh {
    std::vector<float> vertices;  // metres
    std::vector<uint32_t> triangles;
    std::string source;
    grasp_mesh_view view() const {
        return {vertices.data(), vertices.size() / 3, 3 * sizeof(float), triangles.data(), triangles.size() / 3, "",
                source.c_str()};
    }
};

// Throw InputError naming the file when it cannot be read or holds nothing.
PointCloud read_point_cloud(const std::filesystem::path& file, std::string frame = "");
// `scale` converts the file's units to metres (0.001 for millimetres, 0.0254 for inches).
Mesh read_mesh(const std::filesystem::path& file, double scale = 1.0);

}  // namespace grasp::scene
