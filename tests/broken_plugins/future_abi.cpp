// Claims an ABI minor newer than any host knows.
#include <grasp/plugin_api.h>

namespace {
int32_t init() { return 1; }
void deinit() {}
const void* get_factory(const char*) { return nullptr; }
const grasp_plugin_entry_t entry{
    {GRASP_ABI_VERSION_MAJOR, 99, 0}, sizeof(grasp_plugin_entry_t), init, deinit, get_factory};
}  // namespace

extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) { return &entry; }
