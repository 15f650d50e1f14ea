/* A plugin instance: created by the factory, used through its kind's interface, destroyed by the host.
 *
 * Every function of the ABI says which threads may call it, in a tag that opens its comment:
 *   [thread-safe]      any thread, also several at once;
 *   [instance-thread]  a call on one instance: calls on an instance come one at a time (from any thread) unless its
 *                      descriptor has GRASP_FLAG_THREAD_SAFE;
 *   [caller-thread]    a host callback, on the thread of the call it serves and before that call returns;
 *   [creating-thread]  the thread that created the instance.
 * plugin_api/tests/sdk_test.cpp checks that every function carries one. */
#ifndef GRASP_PLUGIN_API_PLUGIN_H
#define GRASP_PLUGIN_API_PLUGIN_H

#include "descriptor.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct grasp_plugin {
    uint32_t struct_size;
    uint32_t reserved;
    const grasp_plugin_descriptor* descriptor; /* the descriptor it was created from */
    void* plugin_data;                         /* the plugin's own */

    /* [creating-thread] Frees the instance; every thread the plugin started is joined before it returns. Called
     * once, on the thread that created it, after every other call on the instance has returned. */
    void (*destroy)(struct grasp_plugin* plugin);

    /* [thread-safe] The interface `interface_id` (e.g. GRASP_SCORING_INTERFACE_ID) or NULL when the instance has
     * none. The pointer is static data of the library. */
    const void* (*get_interface)(const struct grasp_plugin* plugin, const char* interface_id);
} grasp_plugin;

GRASP_ABI_FROZEN_SIZE(grasp_plugin, 40);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin, descriptor, 8);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin, destroy, 24);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin, get_interface, 32);

#ifdef __cplusplus
}
#endif

#endif
