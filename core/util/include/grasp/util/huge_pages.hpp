// Batch commands touch hundreds of MiB of fresh heap. On a virtual machine a page fault costs microseconds, and with
// 4 KiB pages the faults are half the time it takes to load a large dataset (docs/decisions/0007). glibc backs its
// heap with transparent huge pages only when the tunable glibc.malloc.hugetlb is set before the process starts, so
// a batch command restarts itself once with it set.
#pragma once

namespace grasp {

// Call first thing in main. Returns (does nothing) when the kernel's transparent huge pages are not in "madvise"
// mode, when the tunable is already set, under AddressSanitizer (its allocator ignores glibc's), when
// GRASP_HUGE_PAGES=0, or when the restart fails.
void restart_with_huge_pages(char** argv);

}  // namespace grasp
