/* Synthesis: an object model and a gripper in, grasp candidates out, with progress and cancellation. */
#ifndef GRASP_PLUGIN_API_SYNTHESIS_H
#define GRASP_PLUGIN_API_SYNTHESIS_H

#include "plugin.h"
#include "sink.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRASP_SYNTHESIS_INTERFACE_ID "grasp.synthesis/1"

typedef struct grasp_synthesis_request {
    uint32_t struct_size;
    uint32_t reserved;
    const grasp_mesh_view* object_model; /* in metres, object frame */
    const char* gripper_json;            /* the gripper description (JSON object, from configs/grippers); may be "{}" */
    uint64_t seed;                       /* same seed, same output when the plugin is GRASP_FLAG_DETERMINISTIC */
    uint64_t max_candidates;             /* 0 means the plugin's own default */
    double min_quality;                  /* candidates below it are not emitted */
} grasp_synthesis_request;

GRASP_ABI_FROZEN_SIZE(grasp_synthesis_request, 48);
GRASP_ABI_FROZEN_OFFSET(grasp_synthesis_request, gripper_json, 16);
GRASP_ABI_FROZEN_OFFSET(grasp_synthesis_request, min_quality, 40);

typedef struct grasp_synthesis_interface {
    /* [instance-thread] Emits candidates (object frame) to `output` as they are found, reports progress through the
     * host, checks the host's is_cancelled at least every 100 ms and then returns GRASP_ERROR_CANCELLED. */
    grasp_status (*synthesize)(grasp_plugin* plugin, const grasp_synthesis_request* request,
                               const grasp_candidate_sink* output, grasp_message* error);
} grasp_synthesis_interface;

GRASP_ABI_FROZEN_SIZE(grasp_synthesis_interface, 8);

#ifdef __cplusplus
}
#endif

#endif
