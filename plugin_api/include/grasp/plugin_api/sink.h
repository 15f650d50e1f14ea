/* Host-owned output sinks: a plugin hands results to the host instead of allocating memory the host would free. */
#ifndef GRASP_PLUGIN_API_SINK_H
#define GRASP_PLUGIN_API_SINK_H

#include "status.h"
#include "views.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct grasp_candidate_sink {
    void* host_data;
    /* [caller-thread] Copies `candidate` into the host's output. `source_index` is the index, in the input the
     * plugin was given, of the candidate this one derives from (its unknown keys are carried over), or -1 for a new
     * candidate. `origin` is an optional provenance note for the log (may be NULL). Returns GRASP_OK, or an error
     * after which the plugin stops and returns that status. */
    grasp_status (*emit)(void* host_data, const grasp_candidate* candidate, int64_t source_index, const char* origin);
} grasp_candidate_sink;

GRASP_ABI_FROZEN_SIZE(grasp_candidate_sink, 16);

#ifdef __cplusplus
}
#endif

#endif
