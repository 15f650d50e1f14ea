/* ABI version of the plugin interface and the rule for accepting a plugin. */
#ifndef GRASP_PLUGIN_API_VERSION_H
#define GRASP_PLUGIN_API_VERSION_H

#include "abi_assert.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRASP_ABI_VERSION_MAJOR 1u
#define GRASP_ABI_VERSION_MINOR 0u
#define GRASP_ABI_VERSION_PATCH 0u
#define GRASP_ABI_VERSION_INIT \
    { GRASP_ABI_VERSION_MAJOR, GRASP_ABI_VERSION_MINOR, GRASP_ABI_VERSION_PATCH }

typedef struct grasp_abi_version {
    uint32_t major; /* a different major is never loaded */
    uint32_t minor; /* a plugin built against a newer minor than the host's is refused */
    uint32_t patch; /* informational */
} grasp_abi_version;

GRASP_ABI_FROZEN_SIZE(grasp_abi_version, 12);
GRASP_ABI_FROZEN_OFFSET(grasp_abi_version, minor, 4);
GRASP_ABI_FROZEN_OFFSET(grasp_abi_version, patch, 8);

/* Nonzero when a host speaking `host` may load a plugin built against `plugin`. */
static inline int grasp_abi_is_compatible(grasp_abi_version host, grasp_abi_version plugin) {
    return host.major == plugin.major && plugin.minor <= host.minor;
}

#ifdef __cplusplus
}
#endif

#endif
