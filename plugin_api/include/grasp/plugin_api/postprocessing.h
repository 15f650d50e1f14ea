/* Post-processing: one step of a dataset pipeline, a dataset in and a dataset out. */
#ifndef GRASP_PLUGIN_API_POSTPROCESSING_H
#define GRASP_PLUGIN_API_POSTPROCESSING_H

#include "plugin.h"
#include "sink.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRASP_POSTPROCESSING_INTERFACE_ID "grasp.postprocessing/1"

typedef struct grasp_dataset_view {
    uint32_t struct_size;
    uint32_t reserved;
    const char* source_path; /* where the pipeline's data came from, for messages; may be NULL */
    grasp_candidate_array candidates;
} grasp_dataset_view;

GRASP_ABI_FROZEN_SIZE(grasp_dataset_view, 40);
GRASP_ABI_FROZEN_OFFSET(grasp_dataset_view, candidates, 16);

typedef struct grasp_postprocessing_interface {
    /* [instance-thread] Emits the step's output dataset to `output`, in order; a candidate kept or derived from input i
     * is emitted with source_index i. A loader receives an empty input and reads through the host's read_dataset. */
    grasp_status (*process)(grasp_plugin* plugin, const grasp_dataset_view* input, const grasp_candidate_sink* output,
                            grasp_message* error);
} grasp_postprocessing_interface;

GRASP_ABI_FROZEN_SIZE(grasp_postprocessing_interface, 8);

#ifdef __cplusplus
}
#endif

#endif
