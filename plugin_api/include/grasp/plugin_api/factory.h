/* The factory a library offers: it lists its plugins' descriptors and creates instances by id. */
#ifndef GRASP_PLUGIN_API_FACTORY_H
#define GRASP_PLUGIN_API_FACTORY_H

#include "host.h"
#include "plugin.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRASP_PLUGIN_FACTORY_ID "grasp.plugin-factory/1"

/* Static data of the library. */
typedef struct grasp_plugin_factory {
    /* [thread-safe] How many plugins the library holds. */
    uint32_t (*plugin_count)(const struct grasp_plugin_factory* factory);

    /* [thread-safe] The descriptor at `index`, or NULL when `index` is out of range. */
    const grasp_plugin_descriptor* (*get_descriptor)(const struct grasp_plugin_factory* factory, uint32_t index);

    /* [thread-safe] Creates the plugin `plugin_id` configured by `config_json` (a JSON object; the host has checked it
     * against the descriptor's schema, the plugin checks the meaning). `host` outlives the instance. On success `*out`
     * is an instance the host destroys; on failure `*out` is NULL and `error` says why (an unknown id is
     * GRASP_ERROR_INVALID_ARGUMENT, a refused config GRASP_ERROR_INVALID_CONFIG naming the key). */
    grasp_status (*create)(const struct grasp_plugin_factory* factory, const char* plugin_id, const grasp_host* host,
                           const char* config_json, grasp_plugin** out, grasp_message* error);
} grasp_plugin_factory;

GRASP_ABI_FROZEN_SIZE(grasp_plugin_factory, 24);

#ifdef __cplusplus
}
#endif

#endif
