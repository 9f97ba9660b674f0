/* The layout of the current plugin.h (abi/include). */
#include <aidrl/plugin.h>

#include "layout_fields.h"

#define LAYOUT_PREFIX aidrl_current
#include "layout_rows.inc"
