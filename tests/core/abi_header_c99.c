/* plugin.h is plain C99: this file includes it and uses its types under
 * -std=c99 -pedantic -Werror, and checks the frozen v1 layout at compile
 * time (a negative array size is C99's static assertion). Run as a test it
 * also checks the values C code sees for the constants. */
#include <aidrl/plugin.h>

#include "abi_layout_expected.h"

#include <stddef.h>
#include <stdio.h>

#if defined(__x86_64__)
#define CHECK_SIZE(type, bytes) typedef char size_of_##type[(sizeof(type) == (bytes)) ? 1 : -1];
#define CHECK_OFFSET(type, member, bytes) \
  typedef char offset_of_##type##_##member[(offsetof(type, member) == (bytes)) ? 1 : -1];
#define CHECK_LAST(type, member)         \
  typedef char no_tail_padding_in_##type \
      [(sizeof(type) == offsetof(type, member) + sizeof(((type *)0)->member)) ? 1 : -1];
AIDRL_V1_LAYOUT
#undef CHECK_SIZE
#undef CHECK_OFFSET
#undef CHECK_LAST
#endif

/* Every struct starts with its uint32_t struct_size. */
typedef char plant_api_starts_with_size[(offsetof(aidrl_plant_api, struct_size) == 0) ? 1 : -1];
typedef char descriptor_starts_with_size[(offsetof(aidrl_plugin_descriptor, struct_size) == 0) ? 1 : -1];

/* A C plugin can declare its schema and descriptor statically. */
static const aidrl_param_info gain = {sizeof(aidrl_param_info),
                                      AIDRL_PARAM_REAL,
                                      "gain",
                                      1.0,
                                      NULL,
                                      0.0,
                                      10.0,
                                      "V/cm",
                                      "A gain.",
                                      NULL,
                                      AIDRL_PARAM_FLAG_VARIES,
                                      0};
static const aidrl_param_info *const schema[] = {&gain};

static aidrl_status no_reset(aidrl_prior *prior) {
  (void)prior;
  return AIDRL_OK;
}

static const aidrl_prior_api api = {
    sizeof(aidrl_prior_api), NULL, NULL, NULL, no_reset, NULL, NULL, NULL, NULL};
static const aidrl_plugin_descriptor descriptor = {sizeof(aidrl_plugin_descriptor),
                                                   AIDRL_ABI_MAJOR,
                                                   AIDRL_ABI_MINOR,
                                                   AIDRL_KIND_PRIOR,
                                                   "c_check",
                                                   "0.0.1",
                                                   "C99 header check",
                                                   1u,
                                                   schema,
                                                   &api};

int main(void) {
  int failures = 0;
  const aidrl_prior_api *table = (const aidrl_prior_api *)descriptor.api;
  aidrl_plugin_entry_fn entry = NULL;
  (void)entry;
  if (AIDRL_ABI_MAJOR != 1) ++failures;
  if (AIDRL_OK != 0 || AIDRL_E_INVALID_ARG >= 0 || AIDRL_INCOMPLETE <= 0) ++failures;
  if (AIDRL_KIND_PLANT == AIDRL_KIND_PRIOR || AIDRL_KIND_PRIOR == AIDRL_KIND_LEARNER) ++failures;
  if (table->reset(NULL) != AIDRL_OK) ++failures;
  if (descriptor.params[0]->default_value != 1.0) ++failures;
  if (failures != 0) {
    fprintf(stderr, "plugin.h C99 check: %d failure(s)\n", failures);
    return 1;
  }
  printf("plugin.h compiles as C99 and its v1 layout is as frozen\n");
  return 0;
}
