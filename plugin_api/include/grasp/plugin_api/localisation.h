/* Localisation: the pose of a tool or an object, with a quality, within a timeout. */
#ifndef GRASP_PLUGIN_API_LOCALISATION_H
#define GRASP_PLUGIN_API_LOCALISATION_H

#include "plugin.h"
#include "status.h"
#include "views.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRASP_LOCALISATION_INTERFACE_ID "grasp.localisation/1"

typedef struct grasp_pose_request {
    uint32_t struct_size;
    uint32_t reserved;
    double timeout_s;            /* the call returns within this, GRASP_ERROR_TIMEOUT when it ran out */
    double acquisition_window_s; /* average over this window; 0 means one sample */
} grasp_pose_request;

GRASP_ABI_FROZEN_SIZE(grasp_pose_request, 24);

/* Filled by the plugin. */
typedef struct grasp_pose_result {
    uint32_t struct_size;
    uint32_t sample_count; /* samples averaged into `pose` */
    grasp_pose pose;       /* in the world frame, unit quaternion */
    double quality;        /* [0, 1]: tracker quality or registration fitness */
    double timestamp_s;    /* host monotonic-clock time of the (middle of the) acquisition */
} grasp_pose_result;

GRASP_ABI_FROZEN_SIZE(grasp_pose_result, 80);
GRASP_ABI_FROZEN_OFFSET(grasp_pose_result, pose, 8);
GRASP_ABI_FROZEN_OFFSET(grasp_pose_result, quality, 64);

/* Calls on one instance are serialised unless GRASP_FLAG_THREAD_SAFE is set; both may block up to a timeout. */
typedef struct grasp_localisation_interface {
    /* [instance-thread] GRASP_OK when a pose can be had now, GRASP_ERROR_NOT_READY (with the reason) when not. Returns
     * promptly. */
    grasp_status (*check_ready)(grasp_plugin* plugin, grasp_message* error);

    /* [instance-thread] Acquires the pose; GRASP_ERROR_NOT_READY when the target is not visible, GRASP_ERROR_TIMEOUT
     * past the request's timeout, GRASP_ERROR_CANCELLED when the host cancelled. */
    grasp_status (*get_pose)(grasp_plugin* plugin, const grasp_pose_request* request, grasp_pose_result* result,
                             grasp_message* error);
} grasp_localisation_interface;

GRASP_ABI_FROZEN_SIZE(grasp_localisation_interface, 16);

#ifdef __cplusplus
}
#endif

#endif
