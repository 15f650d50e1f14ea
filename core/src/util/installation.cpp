#include <grasp/util/installation.hpp>

namespace grasp::installation {

std::filesystem::path executable_path() { return std::filesystem::canonical("/proc/self/exe"); }

std::filesystem::path prefix() { return executable_path().parent_path().parent_path(); }

std::filesystem::path builtin_plugin_dir() { return prefix() / "lib" / "grasp" / "plugins"; }

std::filesystem::path probe_helper() { return prefix() / "libexec" / "grasp" / "grasp-plugin-probe"; }

std::filesystem::path configs_dir() { return prefix() / "share" / "grasp" / "configs"; }

}  // namespace grasp::installation
