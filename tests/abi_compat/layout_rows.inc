/* Included by frozen_layout.c and current_layout.c after one plugin header,
 * with LAYOUT_PREFIX naming the functions. */
#define FIELD(t, m) {#t, #m, offsetof(t, m), sizeof(((t *)0)->m), sizeof(t)},
#define CONSTANT(c) {#c, (int64_t)(c)},
#define PASTE2(a, b) a##b
#define PASTE(a, b) PASTE2(a, b)

static const aidrl_layout_row layout_rows[] = {AIDRL_V1_0_FIELDS(FIELD)};
static const aidrl_constant_row constant_rows[] = {AIDRL_V1_0_CONSTANTS(CONSTANT)};

const aidrl_layout_row *PASTE(LAYOUT_PREFIX, _layout)(size_t *n) {
  *n = sizeof layout_rows / sizeof layout_rows[0];
  return layout_rows;
}

const aidrl_constant_row *PASTE(LAYOUT_PREFIX, _constants)(size_t *n) {
  *n = sizeof constant_rows / sizeof constant_rows[0];
  return constant_rows;
}

const char *PASTE(LAYOUT_PREFIX, _entry_symbol)(void) { return AIDRL_PLUGIN_ENTRY_SYMBOL; }
