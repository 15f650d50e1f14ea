/* Compile-time checks that freeze the layout of released structs. */
#ifndef GRASP_PLUGIN_API_ABI_ASSERT_H
#define GRASP_PLUGIN_API_ABI_ASSERT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
#define GRASP_ABI_ASSERT(condition, message) static_assert(condition, message)
#else
#define GRASP_ABI_ASSERT(condition, message) _Static_assert(condition, message)
#endif

/* Sizes and offsets are frozen for LP64 targets (x86_64, aarch64), the only ones the project ships. */
#if UINTPTR_MAX == 0xFFFFFFFFFFFFFFFFu
#define GRASP_ABI_LP64 1
#else
#define GRASP_ABI_LP64 0
#endif

#define GRASP_ABI_FROZEN_SIZE(type, bytes) \
    GRASP_ABI_ASSERT(!GRASP_ABI_LP64 || sizeof(type) == (bytes), #type " size is frozen")
#define GRASP_ABI_FROZEN_OFFSET(type, member, bytes) \
    GRASP_ABI_ASSERT(!GRASP_ABI_LP64 || offsetof(type, member) == (bytes), #type "." #member " offset is frozen")

#endif
