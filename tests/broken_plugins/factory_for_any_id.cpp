// Hands out its factory whatever id the host asks for, so a host cannot tell a future factory version it lacks.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("factory-for-any-id");
};

const grasp_plugin_entry_t& sdk_entry() { return *grasp::sdk::Library<Scorer>::entry(); }
const void* any_factory(const char*) { return sdk_entry().get_factory(GRASP_PLUGIN_FACTORY_ID); }
const grasp_plugin_entry_t entry{GRASP_ABI_VERSION_INIT, sizeof(grasp_plugin_entry_t), sdk_entry().init,
                                 sdk_entry().deinit, any_factory};
}  // namespace

extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) { return &entry; }
