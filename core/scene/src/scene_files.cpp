#include <grasp/scene/scene_files.hpp>

#include <grasp/util/diagnostic.hpp>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace grasp::scene {

namespace {

InputError file_error(const std::filesystem::path& file, const std::string& why) {
    return InputError({{Severity::error, {file, 0, 0}, "", why}});
}

std::string lower_extension(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

// PCL 1.13's PCD reader dereferences garbage when the header is not a PCD header ("not a point cloud" segfaults
// loadPCDFile: found by core/scene/tests). The header is checked here first: its keys before DATA, with x, y and z
// among the FIELDS and at least one point. Returns why the header is not one, or "".
std::string pcd_header_problem(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::map<std::string, std::string> keys;
    std::string line;
    for (int lines = 0; lines < 64 && std::getline(in, line); ++lines) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string key, rest;
        words >> key;
        std::getline(words >> std::ws, rest);
        keys[key] = rest;
        if (key == "DATA") break;
    }
    if (!keys.count("DATA")) return "not a PCD file (its header has no DATA line)";
    for (const char* required : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT"}) {
        if (!keys.count(required)) return std::string("not a PCD file (its header has no ") + required + " line)";
    }
    std::istringstream fields(keys["FIELDS"]);
    std::set<std::string> names{std::istream_iterator<std::string>(fields), std::istream_iterator<std::string>()};
    if (!names.count("x") || !names.count("y") || !names.count("z")) return "the PCD file has no x, y and z fields";
    long long width = 0, height = 0;
    std::istringstream(keys["WIDTH"]) >> width;
    std::istringstream(keys["HEIGHT"]) >> height;
    if (width <= 0 || height <= 0) return "the point cloud has no point";
    return "";
}

// Every mesh of the scene graph, with its node transforms, into one triangle list.
void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale, Mesh& out) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        const auto first = static_cast<uint32_t>(out.vertices.size() / 3);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            out.vertices.insert(out.vertices.end(), {static_cast<float>(p.x * scale), static_cast<float>(p.y * scale),
                                                     static_cast<float>(p.z * scale)});
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
            out.triangles.insert(out.triangles.end(),
                                 {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) append_node(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace

PointCloud read_point_cloud(const std::filesystem::path& file, std::string frame) {
    if (!std::filesystem::is_regular_file(file)) throw file_error(file, "cannot open the file");
    pcl::PointCloud<pcl::PointXYZ> cloud;
    const std::string extension = lower_extension(file);
    int status = -1;
    if (extension == ".pcd") {
        if (const std::string problem = pcd_header_problem(file); !problem.empty()) throw file_error(file, problem);
        status = pcl::io::loadPCDFile(file.string(), cloud);
    } else if (extension == ".ply") {
        status = pcl::io::loadPLYFile(file.string(), cloud);
    } else {
        throw file_error(file, "a point cloud is a .pcd or .ply file");
    }
    if (status < 0) throw file_error(file, "PCL could not read the point cloud");
    PointCloud out;
    out.frame = std::move(frame);
    out.xyz.reserve(cloud.size() * 3);
    for (const auto& p : cloud) {
        if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
            out.xyz.insert(out.xyz.end(), {p.x, p.y, p.z});
    }
    if (out.xyz.empty()) throw file_error(file, "the point cloud has no finite point");
    return out;
}

Mesh read_mesh(const std::filesystem::path& file, double scale) {
    if (!std::filesystem::is_regular_file(file)) throw file_error(file, "cannot open the file");
    if (!(scale > 0.0) || !std::isfinite(scale)) throw file_error(file, "the model scale must be positive");
    Assimp::Importer importer;
    // COLLADA files carry their own unit and up axis; everything else is taken as written (times `scale`).
    const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (scene == nullptr || scene->mRootNode == nullptr) {
        throw file_error(file, std::string("assimp could not read the model: ") + importer.GetErrorString());
    }
    Mesh out;
    out.source = file.string();
    append_node(*scene, *scene->mRootNode, aiMatrix4x4(), scale, out);
    if (out.triangles.empty()) throw file_error(file, "the model has no triangles");
    return out;
}

}  // namespace grasp::scene
