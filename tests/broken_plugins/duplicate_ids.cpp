// Two plugins under one id (a copied class whose metadata was not changed): a configuration cannot say which.
#include "minimal_scorer.hpp"

namespace {
class Scorer final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("duplicate-ids");
};
class Copy final : public broken::MinimalScorer {
public:
    using MinimalScorer::MinimalScorer;
    static constexpr auto metadata = BROKEN_METADATA("duplicate-ids").name("broken_duplicate_ids_copy");
};
}  // namespace

GRASP_EXPORT_PLUGINS(Scorer, Copy)
