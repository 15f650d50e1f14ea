// What a depth camera sees of a surface: a z-buffer over dense surface samples. The registration registers a mesh
// model through such partial views (a camera never sees the back of a part, and features computed on the whole
// surface do not match the scene's near edges); the synthetic test scenes are rendered with it too.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <vector>

namespace object_registration {

struct Pinhole {
    int width = 640;
    int height = 480;
    double focal_px = 525.0;
};

// Of `points` in the camera's frame (z forward, x right, y down), the nearest in each pixel. The samples must be
// denser than the pixels, or hidden points show through the gaps.
std::vector<Eigen::Vector3d> visible_points(const std::vector<Eigen::Vector3d>& points, const Pinhole& camera);

// A camera at `eye` looking at `target`, the image's top towards +z (or +y when looking along z).
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

struct ModelView {
    std::vector<float> xyz;  // in the model's frame
    Eigen::Vector3f eye;     // where the camera was, model frame: normals are oriented towards it
};

// The surface seen from 32 directions around it (an icosahedron's and a dodecahedron's vertices: every direction
// within 21° of a view), with pixels of about `pixel_m` on the part.
std::vector<ModelView> model_views(const pcl::PointCloud<pcl::PointNormal>& surface, double pixel_m);

}  // namespace object_registration
