// The two built-in localisation plugins as a catalog, probed once per test binary: what graspd.yaml's localisers are
// checked against in the daemon's tests.
#pragma once

#include "plugin_harness.hpp"

#include <grasp/plugins/catalog.hpp>

#include <chrono>

namespace grasp::daemon::testing {

inline const plugins::Catalog& builtin_localisers() {
    static const auto catalog =
        plugins::Catalog::scan({harness::builtin_plugin("grasp_localisation_static_pose"),
                                harness::builtin_plugin("grasp_localisation_stereo_tracker_tcp")},
                               std::chrono::seconds(10), harness::probe_helper());
    return catalog;
}

}  // namespace grasp::daemon::testing
