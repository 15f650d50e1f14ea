// A complete scorer whose author forgot GRASP_EXPORT_PLUGINS: the library loads and exports nothing.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("no-entry");
};
}  // namespace

// Referenced, so the class is compiled, but never exported.
[[maybe_unused]] const grasp_plugin_entry_t* unexported_entry() { return grasp::sdk::Library<Scorer>::entry(); }
