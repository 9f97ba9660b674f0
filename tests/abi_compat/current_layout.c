/* The layout of the current plugin.h (abi/include). */
#include <aidrl/plugin.h>

#include "layout_fields.h"

#define LAYOUT_PREFIX aidrl_current
#include "layout_rows.inc"

#define END(t, m, v1_0) {#t, #m, offsetof(t, m) + sizeof(((t *)0)->m), sizeof(t), v1_0},
static const aidrl_struct_end_row struct_end_rows[] = {AIDRL_CURRENT_STRUCT_ENDS(END)};

const aidrl_struct_end_row *aidrl_current_struct_ends(size_t *n) {
  *n = sizeof struct_end_rows / sizeof struct_end_rows[0];
  return struct_end_rows;
}
