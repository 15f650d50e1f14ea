/* Everything a plugin or a host needs from the C ABI. */
#ifndef GRASP_PLUGIN_API_H
#define GRASP_PLUGIN_API_H

#include "plugin_api/entry.h"
#include "plugin_api/localisation.h"
#include "plugin_api/postprocessing.h"
#include "plugin_api/scoring.h"
#include "plugin_api/synthesis.h"

#endif
