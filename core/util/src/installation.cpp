#include <grasp/util/installation.hpp>

namespace grasp::installation {

std::filesystem::path executable_path() { return std::filesystem::canonical("/proc/self/exe"); }

// <prefix>/bin/<exe>, or <prefix>/libexec/grasp/<helper>.
std::filesystem::path prefix() {
    const std::filesystem::path folder = executable_path().parent_path();
    if (folder.filename() == "grasp" && folder.parent_path().filename() == "libexec")
        return folder.parent_path().parent_path();
    return folder.parent_path();
}

std::filesystem::path builtin_plugin_dir() { return prefix() / "lib" / "grasp" / "plugins"; }

std::filesystem::path probe_helper() { return prefix() / "libexec" / "grasp" / "grasp-plugin-probe"; }

std::filesystem::path configs_dir() { return prefix() / "share" / "grasp" / "configs"; }

std::filesystem::path beside_or_shipped(const std::filesystem::path& file, const std::string& text) {
    const std::filesystem::path given(text);
    if (given.is_absolute()) return given;
    const std::filesystem::path local = (file.parent_path() / given).lexically_normal();
    std::error_code e;
    if (!std::filesystem::exists(local, e) && std::filesystem::exists(configs_dir() / given, e)) {
        return (configs_dir() / given).lexically_normal();
    }
    return local;
}

std::filesystem::path helper_program(const std::string& name) {
    const auto libexec = prefix() / "libexec" / "grasp" / name;
    return std::filesystem::exists(libexec) ? libexec : prefix() / "bin" / name;
}

std::filesystem::path firmware_elf() {
    const auto installed = prefix() / "share" / "grasp" / "firmware" / "handler_tool.elf";
    return std::filesystem::exists(installed) ? installed : prefix() / "firmware" / "handler_tool.elf";
}

}  // namespace grasp::installation
