/* Scoring: one stage of the run-time selection cascade, scoring many candidates per call. */
#ifndef GRASP_PLUGIN_API_SCORING_H
#define GRASP_PLUGIN_API_SCORING_H

#include "plugin.h"
#include "status.h"
#include "views.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRASP_SCORING_INTERFACE_ID "grasp.scoring/1"

/* What one selection request knows. Candidates are in the object frame unless their parent_frame_id names one
 * of `frames`. */
typedef struct grasp_scoring_context {
    uint32_t struct_size;
    uint32_t reserved;
    grasp_pose object_in_world;
    grasp_pose tcp_in_world;
    const grasp_named_pose* frames; /* further named frames (workspace, robot base, camera ...); may be NULL */
    uint64_t frame_count;
    const grasp_point_cloud_view* scene_cloud; /* NULL when the request has none */
    const grasp_mesh_view* object_model;       /* NULL when the request has none */
} grasp_scoring_context;

GRASP_ABI_FROZEN_SIZE(grasp_scoring_context, 152);
GRASP_ABI_FROZEN_OFFSET(grasp_scoring_context, object_in_world, 8);
GRASP_ABI_FROZEN_OFFSET(grasp_scoring_context, tcp_in_world, 64);
GRASP_ABI_FROZEN_OFFSET(grasp_scoring_context, frames, 120);
GRASP_ABI_FROZEN_OFFSET(grasp_scoring_context, object_model, 144);

#define GRASP_VERDICT_KEEP 0

/* Host-allocated, one entry per input candidate. */
typedef struct grasp_scoring_output {
    double* costs;     /* the stage's contribution to each candidate's cost (metric / weight), finite */
    int32_t* verdicts; /* GRASP_VERDICT_KEEP, or a positive discard reason explained by describe_verdict */
    uint64_t count;
    void* detail_data;
    /* [caller-thread] Optional per-candidate detail for the answer (e.g. "joints" with the IK solution); copied by the
     * host. */
    grasp_status (*emit_detail)(void* detail_data, uint64_t candidate_index, const char* key, const double* values,
                                uint64_t value_count);
} grasp_scoring_output;

GRASP_ABI_FROZEN_SIZE(grasp_scoring_output, 40);
GRASP_ABI_FROZEN_OFFSET(grasp_scoring_output, emit_detail, 32);

/* One instance serves one cascade; calls on it are serialised unless GRASP_FLAG_THREAD_SAFE is set. */
typedef struct grasp_scoring_interface {
    /* [instance-thread] Called once per request before any `score` for it: build per-scene structures here. */
    grasp_status (*prepare)(grasp_plugin* plugin, const grasp_scoring_context* context, grasp_message* error);

    /* [instance-thread] Scores `candidates` (any subset of the request's, in any order; the result of each candidate
     * depends on it and the context only), filling every entry of `output`. */
    grasp_status (*score)(grasp_plugin* plugin, const grasp_scoring_context* context,
                          const grasp_candidate_array* candidates, grasp_scoring_output* output, grasp_message* error);

    /* [thread-safe] A static description of discard reason `verdict` ("outside the distance threshold"), or NULL if
     * unknown. */
    const char* (*describe_verdict)(const grasp_plugin* plugin, int32_t verdict);
} grasp_scoring_interface;

GRASP_ABI_FROZEN_SIZE(grasp_scoring_interface, 24);

#ifdef __cplusplus
}
#endif

#endif
