/* Borrowed data views: poses, candidates, point clouds and meshes. A view and everything it points to is owned
 * by the caller and valid only during the call it is passed to; the callee copies what it keeps. */
#ifndef GRASP_PLUGIN_API_VIEWS_H
#define GRASP_PLUGIN_API_VIEWS_H

#include "abi_assert.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Metres; a unit quaternion (x, y, z, w), as in the dataset standard. */
typedef struct grasp_pose {
    double position[3];
    double orientation[4];
} grasp_pose;

GRASP_ABI_FROZEN_SIZE(grasp_pose, 56);
GRASP_ABI_FROZEN_OFFSET(grasp_pose, orientation, 24);

/* A pose of frame `frame_id` expressed in frame `parent_frame_id` ("" or NULL is the world). */
typedef struct grasp_named_pose {
    const char* frame_id;
    const char* parent_frame_id;
    grasp_pose pose;
} grasp_named_pose;

GRASP_ABI_FROZEN_SIZE(grasp_named_pose, 72);
GRASP_ABI_FROZEN_OFFSET(grasp_named_pose, pose, 16);

/* One grasp candidate of the dataset standard. `struct_size` lets a newer producer append fields. */
typedef struct grasp_candidate {
    uint32_t struct_size;        /* sizeof(grasp_candidate) of the producer */
    int32_t method_type;         /* registry number of the synthesis method */
    int32_t gripper_type;        /* registry number of the gripper model */
    uint32_t reserved;           /* zero */
    const char* id;              /* "candidate_<n>"; NULL when emitting lets the host number it */
    const char* parent_frame_id; /* "" (or NULL) is the object frame */
    grasp_pose pose;             /* the TCP pose at grasp time in the parent frame */
    const double* gripper_parameters;
    uint64_t gripper_parameter_count;
    const double* dofs;
    uint64_t dof_count;
    const char* extra_json; /* JSON object of keys outside the standard (kept and written back); may be NULL */
} grasp_candidate;

GRASP_ABI_FROZEN_SIZE(grasp_candidate, 128);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, id, 16);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, parent_frame_id, 24);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, pose, 32);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, gripper_parameters, 88);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, gripper_parameter_count, 96);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, dofs, 104);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, dof_count, 112);
GRASP_ABI_FROZEN_OFFSET(grasp_candidate, extra_json, 120);

/* `count` candidates, `stride` bytes apart (at least the smaller of the two struct sizes a reader knows). */
typedef struct grasp_candidate_array {
    const grasp_candidate* items;
    uint64_t count;
    uint64_t stride;
} grasp_candidate_array;

GRASP_ABI_FROZEN_SIZE(grasp_candidate_array, 24);

/* `count` points of three floats each, `stride` bytes apart, so that PCL's padded points cross without a copy.
 * `normals` is NULL or laid out like `xyz` with `normal_stride`. */
typedef struct grasp_point_cloud_view {
    const float* xyz;
    uint64_t count;
    uint64_t stride;
    const float* normals;
    uint64_t normal_stride;
    const char* frame_id; /* "" (or NULL) is the world */
} grasp_point_cloud_view;

GRASP_ABI_FROZEN_SIZE(grasp_point_cloud_view, 48);
GRASP_ABI_FROZEN_OFFSET(grasp_point_cloud_view, normals, 24);

/* A triangle mesh in metres: `vertex_count` vertices of three floats, `vertex_stride` bytes apart, and
 * `triangle_count` triangles of three vertex indices each. */
typedef struct grasp_mesh_view {
    const float* vertices;
    uint64_t vertex_count;
    uint64_t vertex_stride;
    const uint32_t* triangles;
    uint64_t triangle_count;
    const char* frame_id;    /* "" (or NULL) is the object frame */
    const char* source_path; /* the file it was read from, for messages; may be NULL */
} grasp_mesh_view;

GRASP_ABI_FROZEN_SIZE(grasp_mesh_view, 56);
GRASP_ABI_FROZEN_OFFSET(grasp_mesh_view, triangles, 24);
GRASP_ABI_FROZEN_OFFSET(grasp_mesh_view, source_path, 48);

#ifdef __cplusplus
}
#endif

#endif
