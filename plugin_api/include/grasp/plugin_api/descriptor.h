/* What a plugin is: identity, kind, capabilities and the JSON Schema of its configuration. */
#ifndef GRASP_PLUGIN_API_DESCRIPTOR_H
#define GRASP_PLUGIN_API_DESCRIPTOR_H

#include "abi_assert.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
    GRASP_KIND_LOCALISATION = 1,   /* tool and object poses */
    GRASP_KIND_SYNTHESIS = 2,      /* offline candidate generation */
    GRASP_KIND_POSTPROCESSING = 3, /* dataset in, dataset out */
    GRASP_KIND_SCORING = 4         /* run-time selection cascade stage */
};

/* Capability flags. */
#define GRASP_FLAG_THREAD_SAFE (1ull << 0)   /* one instance may be called from several threads at once */
#define GRASP_FLAG_DETERMINISTIC (1ull << 1) /* the same input (and seed) always gives the same output */
#define GRASP_FLAG_EXPENSIVE (1ull << 2)     /* scoring: costly per candidate; the cascade evaluates it lazily */
#define GRASP_FLAG_LOADER (1ull << 3)        /* post-processing: reads datasets from files; may start a pipeline */

/* Static data of the library: every string is UTF-8, NUL-terminated and valid while the library is loaded. */
typedef struct grasp_plugin_descriptor {
    uint32_t struct_size;
    uint32_t kind;    /* one of GRASP_KIND_* */
    uint64_t flags;   /* GRASP_FLAG_* */
    const char* id;   /* reverse-DNS, unique: "org.example.scoring.euclidean" */
    const char* name; /* the name configs use for it: "euclidean", "DISTANCE_FILTER" */
    const char* vendor;
    const char* version;       /* semver of the plugin itself */
    const char* description;   /* one sentence */
    const char* license;       /* SPDX expression */
    const char* url;           /* may be "" */
    const char* config_schema; /* JSON Schema of the configuration object */
} grasp_plugin_descriptor;

GRASP_ABI_FROZEN_SIZE(grasp_plugin_descriptor, 80);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin_descriptor, flags, 8);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin_descriptor, id, 16);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin_descriptor, config_schema, 72);

static inline const char* grasp_kind_name(uint32_t kind) {
    switch (kind) {
    case GRASP_KIND_LOCALISATION:
        return "localisation";
    case GRASP_KIND_SYNTHESIS:
        return "synthesis";
    case GRASP_KIND_POSTPROCESSING:
        return "postprocessing";
    case GRASP_KIND_SCORING:
        return "scoring";
    default:
        return "unknown";
    }
}

#ifdef __cplusplus
}
#endif

#endif
