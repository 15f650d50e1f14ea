/* Services the host offers every plugin instance: logging, progress, cancellation, paths and dataset reading. */
#ifndef GRASP_PLUGIN_API_HOST_H
#define GRASP_PLUGIN_API_HOST_H

#include "sink.h"
#include "version.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { GRASP_LOG_TRACE = 0, GRASP_LOG_DEBUG = 1, GRASP_LOG_INFO = 2, GRASP_LOG_WARN = 3, GRASP_LOG_ERROR = 4 };

/* Owned by the host and valid from `create` until `destroy` returns. None of the functions is NULL. */
typedef struct grasp_host {
    uint32_t struct_size;
    uint32_t reserved;
    grasp_abi_version abi_version; /* the ABI the host speaks */
    void* host_data;               /* the host's own; plugins pass the host pointer back untouched */
    const char* name;              /* e.g. "grasp" */
    const char* version;           /* semver of the host */

    /* [thread-safe] Writes `message` (UTF-8, copied) to the host's log at one of the GRASP_LOG_* levels. */
    void (*log)(const struct grasp_host* host, int32_t level, const char* message);

    /* [thread-safe] Reports progress of a long call, `fraction` in [0, 1]; `stage` may be NULL. Cheap: call it as often
     * as useful. */
    void (*report_progress)(const struct grasp_host* host, double fraction, const char* stage);

    /* [thread-safe] Nonzero once the user asked the running call to stop; the plugin then returns
     * GRASP_ERROR_CANCELLED. */
    int32_t (*is_cancelled)(const struct grasp_host* host);

    /* [thread-safe] Resolves `path` against the folder of the configuration the instance was created from (absolute
     * paths are returned unchanged; a host may fall back to a folder of files it ships, such as robot descriptions,
     * when nothing is at the first place) into the caller's `out` of `capacity` bytes, NUL-terminated. Returns
     * GRASP_ERROR_INVALID_ARGUMENT when it does not fit, with `*required` (if not NULL) set to the size needed. */
    grasp_status (*resolve_path)(const struct grasp_host* host, const char* path, char* out, uint32_t capacity,
                                 uint32_t* required);

    /* [thread-safe] Reads the dataset file at `path` (resolved as above) with the host's reader and validator, emitting
     * every candidate to `sink` in file order with `source_index` -1. On failure `error` names the file, line and key.
     */
    grasp_status (*read_dataset)(const struct grasp_host* host, const char* path, const grasp_candidate_sink* sink,
                                 grasp_message* error);
} grasp_host;

GRASP_ABI_FROZEN_SIZE(grasp_host, 88);
GRASP_ABI_FROZEN_OFFSET(grasp_host, abi_version, 8);
GRASP_ABI_FROZEN_OFFSET(grasp_host, host_data, 24);
GRASP_ABI_FROZEN_OFFSET(grasp_host, log, 48);
GRASP_ABI_FROZEN_OFFSET(grasp_host, read_dataset, 80);

#ifdef __cplusplus
}
#endif

#endif
