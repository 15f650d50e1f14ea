// Dereferences NULL in grasp_plugin_entry itself.
#include <grasp/plugin_api.h>

extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) {
    volatile int* nowhere = nullptr;
    *nowhere = 42;
    return nullptr;
}
