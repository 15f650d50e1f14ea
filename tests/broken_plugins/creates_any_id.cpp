// Creates its one plugin for any id, so a configuration naming a plugin that is not there (a typo, a plugin from
// another library) gets this one instead of an error.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("creates-any-id");
};

const grasp_plugin_entry_t& sdk_entry() { return *grasp::sdk::Library<Scorer>::entry(); }
const grasp_plugin_factory& sdk_factory() {
    return *static_cast<const grasp_plugin_factory*>(sdk_entry().get_factory(GRASP_PLUGIN_FACTORY_ID));
}

grasp_status create_whatever_asked(const grasp_plugin_factory*, const char*, const grasp_host* host,
                                   const char* config_json, grasp_plugin** out, grasp_message* error) {
    const grasp_plugin_factory& real = sdk_factory();
    return real.create(&real, real.get_descriptor(&real, 0)->id, host, config_json, out, error);
}
uint32_t plugin_count(const grasp_plugin_factory*) { return sdk_factory().plugin_count(&sdk_factory()); }
const grasp_plugin_descriptor* get_descriptor(const grasp_plugin_factory*, uint32_t index) {
    return sdk_factory().get_descriptor(&sdk_factory(), index);
}

const grasp_plugin_factory factory{plugin_count, get_descriptor, create_whatever_asked};
const void* get_factory(const char* id) {
    return sdk_entry().get_factory(id) == nullptr ? nullptr : static_cast<const void*>(&factory);
}
const grasp_plugin_entry_t entry{GRASP_ABI_VERSION_INIT, sizeof(grasp_plugin_entry_t), sdk_entry().init,
                                 sdk_entry().deinit, get_factory};
}  // namespace

extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) { return &entry; }
