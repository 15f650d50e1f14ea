// Written against the C ABI without the SDK, and lets a C++ exception escape create().
#include <grasp/plugin_api.h>

#include <cstring>
#include <stdexcept>

namespace {
const grasp_plugin_descriptor descriptor{sizeof(grasp_plugin_descriptor),
                                         GRASP_KIND_SCORING,
                                         0,
                                         "org.adaptive-grasp.test.broken-throws",
                                         "broken_throws",
                                         "Adaptive Grasp Planner tests",
                                         "0.0.1",
                                         "A plugin broken on purpose.",
                                         "Apache-2.0",
                                         "",
                                         R"({"type": "object"})"};
uint32_t count(const grasp_plugin_factory*) { return 1; }
const grasp_plugin_descriptor* get(const grasp_plugin_factory*, uint32_t i) { return i == 0 ? &descriptor : nullptr; }
grasp_status create(const grasp_plugin_factory*, const char* id, const grasp_host*, const char*, grasp_plugin** out,
                    grasp_message*) {
    *out = nullptr;
    if (id == nullptr || std::strcmp(id, descriptor.id) != 0) return GRASP_ERROR_INVALID_ARGUMENT;
    throw std::runtime_error("thrown across the C boundary");
}
const grasp_plugin_factory factory{count, get, create};
int32_t init() { return 1; }
void deinit() {}
const void* get_factory(const char* id) {
    return id && std::strcmp(id, GRASP_PLUGIN_FACTORY_ID) == 0 ? &factory : nullptr;
}
const grasp_plugin_entry_t entry{GRASP_ABI_VERSION_INIT, sizeof(grasp_plugin_entry_t), init, deinit, get_factory};
}  // namespace

extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) { return &entry; }
