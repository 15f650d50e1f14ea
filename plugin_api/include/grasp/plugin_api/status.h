/* Status codes returned by every fallible call, and the caller-owned message buffer that explains them. */
#ifndef GRASP_PLUGIN_API_STATUS_H
#define GRASP_PLUGIN_API_STATUS_H

#include "abi_assert.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef int32_t grasp_status;

enum {
    GRASP_OK = 0,
    GRASP_ERROR_INVALID_ARGUMENT = 1, /* a NULL, out-of-range or malformed argument */
    GRASP_ERROR_INVALID_CONFIG = 2,   /* the configuration was refused; the message says which key */
    GRASP_ERROR_NOT_READY = 3,        /* localisation: cannot see the target (yet) */
    GRASP_ERROR_TIMEOUT = 4,          /* the call's own timeout ran out */
    GRASP_ERROR_CANCELLED = 5,        /* the host's cancellation was honoured */
    GRASP_ERROR_IO = 6,               /* a file or link failed */
    GRASP_ERROR_UNSUPPORTED = 7,      /* not implemented by this plugin */
    GRASP_ERROR_INTERNAL = 8,         /* anything else, including an exception caught at the boundary */
    GRASP_ERROR_MOVING = 9            /* localisation: the target moved during the acquisition window */
};

/* Owned by the caller; the callee writes a NUL-terminated UTF-8 message, truncated to `capacity` bytes.
 * Any function taking a `grasp_message*` accepts NULL (no message wanted) and a zero capacity. */
typedef struct grasp_message {
    char* data;
    uint32_t capacity;
    uint32_t reserved; /* zero */
} grasp_message;

GRASP_ABI_FROZEN_SIZE(grasp_message, 16);
GRASP_ABI_FROZEN_OFFSET(grasp_message, capacity, 8);

static inline const char* grasp_status_name(grasp_status status) {
    switch (status) {
    case GRASP_OK:
        return "ok";
    case GRASP_ERROR_INVALID_ARGUMENT:
        return "invalid argument";
    case GRASP_ERROR_INVALID_CONFIG:
        return "invalid config";
    case GRASP_ERROR_NOT_READY:
        return "not ready";
    case GRASP_ERROR_TIMEOUT:
        return "timeout";
    case GRASP_ERROR_CANCELLED:
        return "cancelled";
    case GRASP_ERROR_IO:
        return "i/o error";
    case GRASP_ERROR_UNSUPPORTED:
        return "unsupported";
    case GRASP_ERROR_INTERNAL:
        return "internal error";
    case GRASP_ERROR_MOVING:
        return "target moving";
    default:
        return "unknown status";
    }
}

#ifdef __cplusplus
}
#endif

#endif
