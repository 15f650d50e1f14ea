/* The one symbol a plugin library exports. */
#ifndef GRASP_PLUGIN_API_ENTRY_H
#define GRASP_PLUGIN_API_ENTRY_H

#include "factory.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRASP_PLUGIN_ENTRY_SYMBOL "grasp_plugin_entry"

/* Static data of the library. `abi_version` stays the first member in every future ABI. */
typedef struct grasp_plugin_entry_t {
    grasp_abi_version abi_version; /* the ABI the library was built against */
    uint32_t struct_size;

    /* [thread-safe] Reference-counted: every successful init is paired with one deinit. Returns nonzero on success.
     * The host calls it before anything else. */
    int32_t (*init)(void);
    /* [thread-safe] Undoes one init; the last one frees what init made. */
    void (*deinit)(void);

    /* [thread-safe] The factory `factory_id` (GRASP_PLUGIN_FACTORY_ID) or NULL for an unknown id. Between init and
     * deinit. */
    const void* (*get_factory)(const char* factory_id);
} grasp_plugin_entry_t;

GRASP_ABI_FROZEN_SIZE(grasp_plugin_entry_t, 40);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin_entry_t, struct_size, 12);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin_entry_t, init, 16);
GRASP_ABI_FROZEN_OFFSET(grasp_plugin_entry_t, get_factory, 32);

typedef const grasp_plugin_entry_t* (*grasp_plugin_entry_fn)(void);

#if defined(_WIN32)
#define GRASP_PLUGIN_EXPORT __declspec(dllexport)
#else
#define GRASP_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* [thread-safe] Returns the library's entry; never NULL for a working library. */
GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void);

#ifdef __cplusplus
}
#endif

#endif
