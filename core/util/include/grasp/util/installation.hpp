// Where the installed (or built) files are, found relative to the running executable so that no environment is
// needed: <prefix>/bin/<exe>, <prefix>/lib/grasp/plugins, <prefix>/libexec/grasp, <prefix>/share/grasp/configs.
// The build tree uses the same layout.
#pragma once

#include <filesystem>
#include <string>

namespace grasp::installation {

std::filesystem::path executable_path();
std::filesystem::path prefix();
std::filesystem::path builtin_plugin_dir();
std::filesystem::path probe_helper();
std::filesystem::path configs_dir();
// A path a configuration file names: as written when absolute, else beside `file`, or else among the shipped
// configs when only they have it (meshes/..., grippers/...).
std::filesystem::path beside_or_shipped(const std::filesystem::path& file, const std::string& text);
// A program shipped with grasp (tracker-sim, graspd, handler-tool-twin ...): <prefix>/libexec/grasp or <prefix>/bin.
std::filesystem::path helper_program(const std::string& name);
// The handler tool's firmware ELF: <prefix>/share/grasp/firmware, or <prefix>/firmware in the build tree.
std::filesystem::path firmware_elf();

}  // namespace grasp::installation
