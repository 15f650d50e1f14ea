#include <grasp/util/huge_pages.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace grasp {

namespace {

bool kernel_huge_pages_on_request() {
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string text;
    std::getline(mode, text);
    return text.find("[madvise]") != std::string::npos;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool under_address_sanitizer = true;
#else
constexpr bool under_address_sanitizer = false;
#endif

}  // namespace

void restart_with_huge_pages(char** argv) {
    if (under_address_sanitizer) return;
    const char* opt_out = std::getenv("GRASP_HUGE_PAGES");
    if (opt_out != nullptr && std::string(opt_out) == "0") return;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    const std::string current = tunables ? tunables : "";
    if (current.find("glibc.malloc.hugetlb") != std::string::npos || !kernel_huge_pages_on_request()) return;
    const std::string wanted = (current.empty() ? "" : current + ":") + "glibc.malloc.hugetlb=1";
    if (::setenv("GLIBC_TUNABLES", wanted.c_str(), 1) != 0) return;
    ::execv("/proc/self/exe", argv);
    // Only reached when the restart failed: carry on with ordinary pages.
    if (tunables) {
        ::setenv("GLIBC_TUNABLES", tunables, 1);
    } else {
        ::unsetenv("GLIBC_TUNABLES");
    }
}

}  // namespace grasp
