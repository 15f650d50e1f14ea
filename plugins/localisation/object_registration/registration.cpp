#include "registration.hpp"

#include <pcl/common/transforms.h>
#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/icp_nl.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <random>

namespace object_registration {
namespace {

using SceneCloud = pcl::PointCloud<pcl::PointNormal>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

template <class Cloud>
typename Cloud::Ptr voxel(const Cloud& input, double leaf) {
    auto output = std::make_shared<Cloud>();
    pcl::VoxelGrid<typename Cloud::PointType> grid;
    grid.setInputCloud(std::make_shared<Cloud>(input));
    const auto l = static_cast<float>(leaf);
    grid.setLeafSize(l, l, l);
    grid.filter(*output);
    return output;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<float>& xyz) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    cloud->resize(xyz.size() / 3);
    for (std::size_t i = 0; i < cloud->size(); ++i)
        (*cloud)[i].getVector3fMap() = Eigen::Map<const Eigen::Vector3f>(&xyz[3 * i]);
    return cloud;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr crop(pcl::PointCloud<pcl::PointXYZ>::Ptr cloud, const std::optional<CropBox>& box) {
    if (!box) return cloud;
    pcl::CropBox<pcl::PointXYZ> filter;
    filter.setInputCloud(cloud);
    filter.setMin(box->min.homogeneous());
    filter.setMax(box->max.homogeneous());
    auto output = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    filter.filter(*output);
    return output;
}

// The dominant plane is found on the coarse cloud (fast) and its points removed from the full one, so neither
// resolution keeps the table the object stands on.
pcl::PointCloud<pcl::PointXYZ>::Ptr without_support_plane(pcl::PointCloud<pcl::PointXYZ>::Ptr cloud,
                                                          const Settings& settings) {
    if (!settings.remove_support_plane) return cloud;
    const auto coarse = voxel(*cloud, settings.voxel_leaf_m);
    if (coarse->size() < 3) return cloud;
    pcl::SACSegmentation<pcl::PointXYZ> segmentation;
    segmentation.setModelType(pcl::SACMODEL_PLANE);
    segmentation.setMethodType(pcl::SAC_RANSAC);
    segmentation.setDistanceThreshold(settings.plane_distance_m);
    segmentation.setMaxIterations(200);
    segmentation.setInputCloud(coarse);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients plane;
    segmentation.segment(inliers, plane);
    if (plane.values.size() != 4 || static_cast<double>(inliers.indices.size()) <
                                        settings.plane_min_fraction * static_cast<double>(coarse->size())) {
        return cloud;
    }
    const Eigen::Vector4f coefficients(plane.values[0], plane.values[1], plane.values[2], plane.values[3]);
    auto output = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    output->reserve(cloud->size());
    for (const auto& point : *cloud) {
        if (std::abs(coefficients.dot(point.getVector4fMap())) > settings.plane_distance_m) output->push_back(point);
    }
    return output;
}

// Normals point towards the camera at `eye`, as a camera sees a surface.
SceneCloud::Ptr with_normals(const pcl::PointCloud<pcl::PointXYZ>& points, double radius,
                             const Eigen::Vector3f& eye = Eigen::Vector3f::Zero()) {
    auto input = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(points);
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setInputCloud(input);
    estimation.setRadiusSearch(radius);
    estimation.setViewPoint(eye.x(), eye.y(), eye.z());
    pcl::PointCloud<pcl::Normal> normals;
    estimation.compute(normals);
    auto output = std::make_shared<SceneCloud>();
    output->reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!std::isfinite(normals[i].normal_x)) continue;  // too few neighbours
        pcl::PointNormal p;
        p.getVector3fMap() = points[i].getVector3fMap();
        p.getNormalVector3fMap() = normals[i].getNormalVector3fMap();
        output->push_back(p);
    }
    return output;
}

SceneCloud::Ptr view_at(const ModelView& view, double leaf, double normal_radius) {
    return with_normals(*voxel(*to_pcl(view.xyz), leaf), normal_radius, view.eye);
}

// The surface the fitness is measured on: a mesh keeps its face normals (averaged per voxel), which say which
// points face the camera.
SceneCloud::Ptr surface_at(const Model& model, double leaf) {
    auto output = voxel(model.points, leaf);
    for (auto& p : *output) p.getNormalVector3fMap().normalize();
    return output;
}

Features::Ptr features(const SceneCloud::Ptr& cloud, double radius) {
    pcl::FPFHEstimationOMP<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> estimation;
    estimation.setInputCloud(cloud);
    estimation.setInputNormals(cloud);
    estimation.setRadiusSearch(radius);
    auto output = std::make_shared<Features>();
    estimation.compute(*output);
    return output;
}

struct Coarse {
    Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
    std::size_t inliers = 0;
    int iterations = 0;
    bool found = false;
    double fraction(const SceneCloud& view) const {
        return view.empty() ? 0.0 : static_cast<double>(inliers) / static_cast<double>(view.size());
    }
};

Coarse coarse_alignment(const SceneCloud::Ptr& model, const Features::Ptr& model_features, const SceneCloud::Ptr& scene,
                        const Features::Ptr& scene_features, const Settings& settings,
                        const std::function<bool()>& cancelled) {
    pcl::SampleConsensusPrerejective<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> alignment;
    alignment.setInputSource(model);
    alignment.setSourceFeatures(model_features);
    alignment.setInputTarget(scene);
    alignment.setTargetFeatures(scene_features);
    alignment.setNumberOfSamples(settings.ransac_samples);
    alignment.setCorrespondenceRandomness(settings.ransac_correspondence_randomness);
    alignment.setSimilarityThreshold(static_cast<float>(settings.ransac_similarity));
    alignment.setMaxCorrespondenceDistance(settings.ransac_max_correspondence_m);
    alignment.setInlierFraction(static_cast<float>(settings.ransac_inlier_fraction));
    Coarse best;
    SceneCloud aligned;
    while (best.iterations < settings.ransac_iterations) {
        if (cancelled()) throw Cancelled();
        const int chunk = std::min(settings.ransac_chunk_iterations, settings.ransac_iterations - best.iterations);
        alignment.setMaximumIterations(chunk);
        alignment.align(aligned);
        best.iterations += chunk;
        if (alignment.hasConverged() && alignment.getInliers().size() > best.inliers) {
            best.inliers = alignment.getInliers().size();
            best.transform = alignment.getFinalTransformation();
            best.found = true;
        }
        if (best.fraction(*model) >= settings.ransac_accept_fraction) break;
    }
    return best;
}

template <class Icp>
Eigen::Matrix4f refine(Icp& icp, const SceneCloud::Ptr& model, const SceneCloud::Ptr& scene,
                       const Eigen::Matrix4f& guess, double max_correspondence, int iterations) {
    icp.setInputSource(model);
    icp.setInputTarget(scene);
    icp.setMaxCorrespondenceDistance(max_correspondence);
    icp.setMaximumIterations(iterations);
    icp.setTransformationEpsilon(1e-9);
    SceneCloud aligned;
    icp.align(aligned, guess);
    return icp.hasConverged() ? Eigen::Matrix4f(icp.getFinalTransformation()) : guess;
}

struct Fit {
    double fitness = 0.0;
    double rmse = 0.0;
};

// Only model points whose normal faces the camera can be seen; a cloud model's normals carry no such meaning, so
// all of its points count.
Fit fit(const SceneCloud& model, bool normals_meaningful, const SceneCloud::Ptr& scene,
        const Eigen::Matrix4f& transform, double inlier_distance) {
    SceneCloud placed;
    pcl::transformPointCloudWithNormals(model, placed, transform);
    pcl::KdTreeFLANN<pcl::PointNormal> tree;
    tree.setInputCloud(scene);
    std::size_t considered = 0;
    std::size_t inliers = 0;
    double squared_sum = 0.0;
    pcl::Indices index(1);
    std::vector<float> squared(1);
    const double limit = inlier_distance * inlier_distance;
    for (const auto& p : placed) {
        if (normals_meaningful && p.getNormalVector3fMap().dot(p.getVector3fMap()) >= 0.0f) continue;
        ++considered;
        if (tree.nearestKSearch(p, 1, index, squared) == 1 && squared[0] <= limit) {
            ++inliers;
            squared_sum += squared[0];
        }
    }
    if (considered == 0 || inliers == 0) return {};
    return {static_cast<double>(inliers) / static_cast<double>(considered),
            std::sqrt(squared_sum / static_cast<double>(inliers))};
}

struct PreparedScene {
    SceneCloud::Ptr coarse;
    Features::Ptr features;
    SceneCloud::Ptr fine;
};

// One search: every view's coarse pose with `iterations` RANSAC iterations, the best refined. `result` keeps the
// better of what it held and what this search found.
void search(const Model& model, const PreparedScene& scene, const Settings& settings, int iterations,
            const std::function<bool()>& cancelled, Result& result) {
    struct Searched {
        std::size_t view;
        SceneCloud::Ptr coarse;
        Coarse pose;
        double coarse_fitness = 0.0;
    };
    Settings pass = settings;
    pass.ransac_iterations = iterations;
    std::vector<Searched> searched;
    for (std::size_t v = 0; v < model.views.size(); ++v) {
        if (cancelled()) throw Cancelled();
        auto view = view_at(model.views[v], settings.voxel_leaf_m, settings.normal_radius_m);
        if (view->size() < 10) continue;
        const Coarse pose = coarse_alignment(view, features(view, settings.feature_radius_m), scene.coarse,
                                             scene.features, pass, cancelled);
        result.ransac_iterations += pose.iterations;
        if (pose.found) searched.push_back({v, std::move(view), pose, 0.0});
    }
    if (searched.empty()) return;
    result.coarse_found = true;
    // A view's RANSAC score says how well the view fits, not the model: a wrong pose of a partial view can fit
    // as well as the right one. The whole surface's fitness at the coarse resolution ranks them for refinement.
    const auto coarse_surface = surface_at(model, settings.voxel_leaf_m);
    const double coarse_inlier_distance = std::max(settings.inlier_distance_m, settings.voxel_leaf_m);
    for (Searched& s : searched) {
        s.coarse_fitness =
            fit(*coarse_surface, model.has_normals, scene.coarse, s.pose.transform, coarse_inlier_distance).fitness;
    }
    std::sort(searched.begin(), searched.end(),
              [](const Searched& a, const Searched& b) { return a.coarse_fitness > b.coarse_fitness; });
    searched.resize(std::min(searched.size(), static_cast<std::size_t>(std::max(settings.refined_views, 1))));
    const auto surface = surface_at(model, settings.fine_leaf_m);
    for (const Searched& s : searched) {
        if (cancelled()) throw Cancelled();
        pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> point_to_point;
        Eigen::Matrix4f transform = refine(point_to_point, s.coarse, scene.coarse, s.pose.transform,
                                           settings.icp_max_correspondence_m, settings.icp_iterations);
        pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> point_to_plane;
        transform = refine(point_to_plane, view_at(model.views[s.view], settings.fine_leaf_m, settings.normal_radius_m),
                           scene.fine, transform, settings.fine_icp_max_correspondence_m, settings.icp_iterations);
        const Fit f = fit(*surface, model.has_normals, scene.fine, transform, settings.inlier_distance_m);
        if (f.fitness > result.fitness) {
            result.fitness = f.fitness;
            result.rmse_m = f.rmse;
            result.model_to_scene = transform;
            result.view = static_cast<int>(s.view);
            result.model_points = s.coarse->size();
        }
    }
}

}  // namespace

Result register_model(const Model& model, const std::vector<float>& scene_xyz, const Settings& settings,
                      const std::function<bool()>& cancelled) {
    const auto start = std::chrono::steady_clock::now();
    auto cloud = without_support_plane(crop(to_pcl(scene_xyz), settings.crop), settings);
    if (cancelled()) throw Cancelled();
    PreparedScene scene;
    scene.coarse = with_normals(*voxel(*cloud, settings.voxel_leaf_m), settings.normal_radius_m);
    if (scene.coarse->size() < 10) {
        throw std::invalid_argument("the scene has " + std::to_string(scene.coarse->size()) +
                                    " points left after cropping and removing the support plane");
    }
    if (std::none_of(model.views.begin(), model.views.end(), [&](const ModelView& v) {
            return view_at(v, settings.voxel_leaf_m, settings.normal_radius_m)->size() >= 10;
        })) {
        throw std::invalid_argument("the model has fewer than 10 points at a " + std::to_string(settings.voxel_leaf_m) +
                                    " m voxel leaf");
    }
    if (cancelled()) throw Cancelled();
    scene.features = features(scene.coarse, settings.feature_radius_m);
    if (cancelled()) throw Cancelled();
    scene.fine = with_normals(*voxel(*cloud, settings.fine_leaf_m), settings.normal_radius_m);

    Result result;
    result.scene_points = scene.coarse->size();
    // PCL samples with rand(): seeding it is the only handle on its randomness.
    std::srand(settings.seed);
    search(model, scene, settings, settings.ransac_iterations, cancelled, result);
    if (result.fitness < settings.retry_below_fitness &&
        settings.ransac_retry_iterations > settings.ransac_iterations) {
        search(model, scene, settings, settings.ransac_retry_iterations, cancelled, result);
        result.retried = true;
    }
    result.fitness = std::max(result.fitness, 0.0);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

Model sample_mesh(const std::vector<float>& vertices, const std::vector<uint32_t>& triangles, std::size_t count,
                  unsigned seed, double view_pixel_m) {
    const std::size_t faces = triangles.size() / 3;
    std::vector<double> cumulative_area(faces);
    std::vector<Eigen::Vector3f> normals(faces);
    double total = 0.0;
    auto vertex = [&](uint32_t index) { return Eigen::Map<const Eigen::Vector3f>(&vertices[3 * index]); };
    for (std::size_t f = 0; f < faces; ++f) {
        const Eigen::Vector3f a = vertex(triangles[3 * f]), b = vertex(triangles[3 * f + 1]),
                              c = vertex(triangles[3 * f + 2]);
        const Eigen::Vector3f cross = (b - a).cross(c - a);
        total += 0.5 * cross.norm();
        cumulative_area[f] = total;
        normals[f] = cross.normalized();
    }
    Model model;
    model.has_normals = true;
    if (!(total > 0.0)) return model;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> area(0.0, total);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    model.points.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto f = static_cast<std::size_t>(
            std::lower_bound(cumulative_area.begin(), cumulative_area.end(), area(random)) - cumulative_area.begin());
        const std::size_t face = std::min(f, faces - 1);
        float u = unit(random), v = unit(random);
        if (u + v > 1.0f) {
            u = 1.0f - u;
            v = 1.0f - v;
        }
        const Eigen::Vector3f a = vertex(triangles[3 * face]), b = vertex(triangles[3 * face + 1]),
                              c = vertex(triangles[3 * face + 2]);
        pcl::PointNormal p;
        p.getVector3fMap() = a + u * (b - a) + v * (c - a);
        p.getNormalVector3fMap() = normals[face];
        model.points.push_back(p);
    }
    model.views = model_views(model.points, view_pixel_m);
    return model;
}

Model cloud_model(const std::vector<float>& xyz, const Eigen::Vector3f& eye) {
    Model model;
    model.views.push_back({xyz, eye});
    model.points.resize(xyz.size() / 3);
    for (std::size_t i = 0; i < model.points.size(); ++i) {
        model.points[i].getVector3fMap() = Eigen::Map<const Eigen::Vector3f>(&xyz[3 * i]);
        model.points[i].getNormalVector3fMap().setZero();
    }
    return model;
}

}  // namespace object_registration
