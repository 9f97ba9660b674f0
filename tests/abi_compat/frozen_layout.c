/* The layout of plugin.h as frozen at version 1.0. */
#include <aidrl/plugin_v1_0.h>

#include "layout_fields.h"

#define LAYOUT_PREFIX aidrl_frozen
#include "layout_rows.inc"
