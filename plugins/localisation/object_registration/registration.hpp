// The registration pipeline of object_registration, free of the plugin ABI so that tests and benchmarks run it
// directly: a model is found in a scene cloud taken by a camera at the scene's origin. Crop, remove the support
// plane, downsample; then for each partial view of the model, FPFH features + SampleConsensusPrerejective for a
// coarse pose; the best views refined by ICP point-to-point then point-to-plane at a finer resolution; and a
// fitness that says how much of the model the camera should see is explained by the scene.
#pragma once

#include "model_views.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace object_registration {

using ModelCloud = pcl::PointCloud<pcl::PointNormal>;

struct Model {
    ModelCloud points;  // the whole surface
    // Mesh models carry their outward face normals, and their fitness counts the points facing the camera; a cloud
    // model has no outside, and all of its points count.
    bool has_normals = false;
    std::vector<ModelView> views;  // what is matched against the scene
};

struct CropBox {
    Eigen::Vector3f min;
    Eigen::Vector3f max;
};

struct Settings {
    double voxel_leaf_m = 0.01;
    double fine_leaf_m = 0.004;
    std::optional<CropBox> crop;  // in the scene's (camera's) frame
    bool remove_support_plane = true;
    double plane_distance_m = 0.01;
    double plane_min_fraction = 0.1;  // a smaller "plane" is not a support
    double normal_radius_m = 0.03;
    double feature_radius_m = 0.05;
    int ransac_iterations = 5000;        // per view
    int ransac_chunk_iterations = 1000;  // cancellation and early acceptance are checked between chunks
    int ransac_samples = 3;
    int ransac_correspondence_randomness = 5;
    double ransac_similarity = 0.9;
    double ransac_max_correspondence_m = 0.025;
    double ransac_inlier_fraction = 0.25;
    double ransac_accept_fraction = 0.6;  // a pose explaining this share of the view ends the view's search
    // A best fitness below `retry_below_fitness` searches again with `ransac_retry_iterations` per view: hard views
    // of a part need more samples, and only scenes that need them pay.
    double retry_below_fitness = 0.6;  // the plugin sets its min_fitness
    int ransac_retry_iterations = 20000;
    int refined_views = 3;  // the views whose coarse poses explain most of the model's surface are refined
    int icp_iterations = 50;
    double icp_max_correspondence_m = 0.02;
    double fine_icp_max_correspondence_m = 0.008;
    double inlier_distance_m = 0.006;
    unsigned seed = 1;
};

struct Result {
    Eigen::Matrix4f model_to_scene = Eigen::Matrix4f::Identity();
    // [0, 1]: the share of the model points facing the camera that have a scene point near (-1 until registered)
    double fitness = -1.0;
    double rmse_m = 0.0;           // of those inliers
    std::size_t scene_points = 0;  // after crop and plane removal, at the coarse resolution
    std::size_t model_points = 0;  // of the chosen view, at the coarse resolution
    int view = -1;                 // the chosen view
    int ransac_iterations = 0;     // over all views
    bool coarse_found = false;
    bool retried = false;
    double seconds = 0.0;
};

struct Cancelled : std::runtime_error {
    Cancelled() : std::runtime_error("registration cancelled") {}
};

// Throws Cancelled when `cancelled` turns true (checked between stages and RANSAC chunks), std::invalid_argument
// when the scene or the model has too few points left to register.
Result register_model(const Model& model, const std::vector<float>& scene_xyz, const Settings& settings,
                      const std::function<bool()>& cancelled);

// Area-weighted samples of a triangle mesh with the faces' normals (counter-clockwise winding is outward), and
// its views with pixels of `view_pixel_m`.
Model sample_mesh(const std::vector<float>& vertices, const std::vector<uint32_t>& triangles, std::size_t count,
                  unsigned seed, double view_pixel_m = 0.0025);
// A model cloud is one view, taken from `eye` (its camera, in the model's frame).
Model cloud_model(const std::vector<float>& xyz, const Eigen::Vector3f& eye = Eigen::Vector3f::Zero());

}  // namespace object_registration
