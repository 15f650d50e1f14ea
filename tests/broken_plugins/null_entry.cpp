// The entry function exists but returns NULL.
#include <grasp/plugin_api.h>

extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) { return nullptr; }
