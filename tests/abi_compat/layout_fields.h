/* Every member and constant of plugin.h version 1.0, as X-macros: expanded
 * once against the frozen v1.0 header and once against the current one, so
 * the test compares the two layouts member by member on this compiler. A
 * later minor may append members and constants, never move or drop these. */
#ifndef AIDRL_ABI_COMPAT_LAYOUT_FIELDS_H
#define AIDRL_ABI_COMPAT_LAYOUT_FIELDS_H

#include <stddef.h>
#include <stdint.h>

/* The tables are laid out by hand, several entries a line; clang-format
 * would fold them into one ragged macro. */
/* clang-format off */
#define AIDRL_V1_0_FIELDS(FIELD)                                                                                \
  FIELD(aidrl_param_info, struct_size) FIELD(aidrl_param_info, type) FIELD(aidrl_param_info, name)              \
  FIELD(aidrl_param_info, default_value) FIELD(aidrl_param_info, default_text)                                 \
  FIELD(aidrl_param_info, min_value) FIELD(aidrl_param_info, max_value) FIELD(aidrl_param_info, unit)          \
  FIELD(aidrl_param_info, doc) FIELD(aidrl_param_info, choices) FIELD(aidrl_param_info, flags)                 \
  FIELD(aidrl_host, struct_size) FIELD(aidrl_host, abi_minor) FIELD(aidrl_host, ctx) FIELD(aidrl_host, log)    \
  FIELD(aidrl_host, param_real) FIELD(aidrl_host, param_text) FIELD(aidrl_host, param_list)                    \
  FIELD(aidrl_host, monotonic_ns) FIELD(aidrl_host, stop_requested)                                            \
  FIELD(aidrl_plant_info, struct_size) FIELD(aidrl_plant_info, flags) FIELD(aidrl_plant_info, n_state)         \
  FIELD(aidrl_plant_info, n_output) FIELD(aidrl_plant_info, n_input) FIELD(aidrl_plant_info, sample_time_s)    \
  FIELD(aidrl_plant_info, input_min) FIELD(aidrl_plant_info, input_max) FIELD(aidrl_plant_info, input_safe)    \
  FIELD(aidrl_plant_info, state_min) FIELD(aidrl_plant_info, state_max) FIELD(aidrl_plant_info, output_min)    \
  FIELD(aidrl_plant_info, output_max) FIELD(aidrl_plant_info, state_names)                                     \
  FIELD(aidrl_plant_info, state_units) FIELD(aidrl_plant_info, output_names)                                   \
  FIELD(aidrl_plant_info, output_units) FIELD(aidrl_plant_info, input_names)                                   \
  FIELD(aidrl_plant_info, input_units)                                                                         \
  FIELD(aidrl_plant_api, struct_size) FIELD(aidrl_plant_api, create) FIELD(aidrl_plant_api, destroy)           \
  FIELD(aidrl_plant_api, last_error) FIELD(aidrl_plant_api, info) FIELD(aidrl_plant_api, reset)                \
  FIELD(aidrl_plant_api, step) FIELD(aidrl_plant_api, safe_stop) FIELD(aidrl_plant_api, set_param)             \
  FIELD(aidrl_tuning_plant, struct_size) FIELD(aidrl_tuning_plant, ctx) FIELD(aidrl_tuning_plant, info)        \
  FIELD(aidrl_tuning_plant, reset) FIELD(aidrl_tuning_plant, step) FIELD(aidrl_tuning_plant, n_episodes)       \
  FIELD(aidrl_tuning_plant, episode_steps) FIELD(aidrl_tuning_plant, setpoints)                                \
  FIELD(aidrl_tuning_plant, initial_states) FIELD(aidrl_tuning_plant, seed)                                    \
  FIELD(aidrl_prior_api, struct_size) FIELD(aidrl_prior_api, create) FIELD(aidrl_prior_api, destroy)           \
  FIELD(aidrl_prior_api, last_error) FIELD(aidrl_prior_api, reset) FIELD(aidrl_prior_api, compute)             \
  FIELD(aidrl_prior_api, tune) FIELD(aidrl_prior_api, get_param)                                               \
  FIELD(aidrl_learner_config, struct_size) FIELD(aidrl_learner_config, n_obs)                                  \
  FIELD(aidrl_learner_config, n_action) FIELD(aidrl_learner_config, residual) FIELD(aidrl_learner_config, seed) \
  FIELD(aidrl_learner_config, steps_per_update)                                                                \
  FIELD(aidrl_learner_stats, struct_size) FIELD(aidrl_learner_stats, count) FIELD(aidrl_learner_stats, names)  \
  FIELD(aidrl_learner_stats, values)                                                                           \
  FIELD(aidrl_learner_api, struct_size) FIELD(aidrl_learner_api, create) FIELD(aidrl_learner_api, destroy)     \
  FIELD(aidrl_learner_api, last_error) FIELD(aidrl_learner_api, act) FIELD(aidrl_learner_api, observe)         \
  FIELD(aidrl_learner_api, update) FIELD(aidrl_learner_api, state_size) FIELD(aidrl_learner_api, save_state)   \
  FIELD(aidrl_learner_api, load_state)                                                                         \
  FIELD(aidrl_plugin_descriptor, struct_size) FIELD(aidrl_plugin_descriptor, abi_major)                        \
  FIELD(aidrl_plugin_descriptor, abi_minor) FIELD(aidrl_plugin_descriptor, kind)                               \
  FIELD(aidrl_plugin_descriptor, name) FIELD(aidrl_plugin_descriptor, version)                                 \
  FIELD(aidrl_plugin_descriptor, description) FIELD(aidrl_plugin_descriptor, n_params)                         \
  FIELD(aidrl_plugin_descriptor, params) FIELD(aidrl_plugin_descriptor, api)

#define AIDRL_V1_0_CONSTANTS(CONSTANT)                                                                     \
  CONSTANT(AIDRL_ABI_MAJOR) CONSTANT(AIDRL_OK) CONSTANT(AIDRL_INCOMPLETE) CONSTANT(AIDRL_E_DISCARD)        \
  CONSTANT(AIDRL_E_INVALID_ARG) CONSTANT(AIDRL_E_BAD_STATE) CONSTANT(AIDRL_E_UNSUPPORTED)                  \
  CONSTANT(AIDRL_E_VERSION) CONSTANT(AIDRL_E_IO) CONSTANT(AIDRL_E_TIMEOUT) CONSTANT(AIDRL_E_NOMEM)         \
  CONSTANT(AIDRL_E_FORMAT) CONSTANT(AIDRL_E_INTERNAL) CONSTANT(AIDRL_E_FATAL) CONSTANT(AIDRL_KIND_PLANT)   \
  CONSTANT(AIDRL_KIND_PRIOR) CONSTANT(AIDRL_KIND_LEARNER) CONSTANT(AIDRL_LOG_DEBUG) CONSTANT(AIDRL_LOG_INFO) \
  CONSTANT(AIDRL_LOG_WARNING) CONSTANT(AIDRL_LOG_ERROR) CONSTANT(AIDRL_PARAM_REAL) CONSTANT(AIDRL_PARAM_INT) \
  CONSTANT(AIDRL_PARAM_BOOL) CONSTANT(AIDRL_PARAM_STRING) CONSTANT(AIDRL_PARAM_REAL_LIST)                  \
  CONSTANT(AIDRL_PARAM_INT_LIST) CONSTANT(AIDRL_PARAM_FLAG_VARIES) CONSTANT(AIDRL_PARAM_FLAG_OPTIONAL)     \
  CONSTANT(AIDRL_PLANT_FLAG_SIMULATOR) CONSTANT(AIDRL_PLANT_FLAG_REALTIME)
/* clang-format on */

/* The last member of every struct of the current plugin.h, with the
 * struct's AIDRL_<STRUCT>_SIZE_V1_0 constant (0 for a struct added after
 * 1.0): expanded against the current header only (the frozen one has
 * neither reserved members nor the constants). When a minor appends a
 * member, it becomes the last one here (1.1: aidrl_plant_info's
 * state_start; 1.2: the tables' describe_law and describe_policy, and the
 * three description structs). */
#define AIDRL_CURRENT_STRUCT_ENDS(END)                                 \
  END(aidrl_param_info, reserved0, AIDRL_PARAM_INFO_SIZE_V1_0)         \
  END(aidrl_host, stop_requested, AIDRL_HOST_SIZE_V1_0)                \
  END(aidrl_plant_info, state_start, AIDRL_PLANT_INFO_SIZE_V1_0)       \
  END(aidrl_plant_api, set_param, AIDRL_PLANT_API_SIZE_V1_0)           \
  END(aidrl_tuning_plant, seed, AIDRL_TUNING_PLANT_SIZE_V1_0)          \
  END(aidrl_prior_law, reserved0, 0)                                   \
  END(aidrl_dense_layer, bias, 0)                                      \
  END(aidrl_policy_network, reserved0, 0)                              \
  END(aidrl_prior_api, describe_law, AIDRL_PRIOR_API_SIZE_V1_0)        \
  END(aidrl_learner_config, reserved0, AIDRL_LEARNER_CONFIG_SIZE_V1_0) \
  END(aidrl_learner_stats, values, AIDRL_LEARNER_STATS_SIZE_V1_0)      \
  END(aidrl_learner_api, describe_policy, AIDRL_LEARNER_API_SIZE_V1_0) \
  END(aidrl_plugin_descriptor, api, AIDRL_PLUGIN_DESCRIPTOR_SIZE_V1_0)

/* One row per struct of the current header: its last member, where that
 * member ends, sizeof, and the 1.0 size the header declares. */
typedef struct aidrl_struct_end_row {
  const char *type;
  const char *last_member;
  size_t last_member_end;
  size_t type_size;
  size_t size_v1_0;
} aidrl_struct_end_row;

/* One row per member: where it is and how big it and its struct are. */
typedef struct aidrl_layout_row {
  const char *type;
  const char *member;
  size_t offset;
  size_t member_size;
  size_t type_size;
} aidrl_layout_row;

/* One row per constant. */
typedef struct aidrl_constant_row {
  const char *name;
  int64_t value;
} aidrl_constant_row;

#ifdef __cplusplus
extern "C" {
#endif
/* In frozen_layout.c (v1.0 header) and current_layout.c (abi/include). */
const aidrl_layout_row *aidrl_frozen_layout(size_t *n);
const aidrl_layout_row *aidrl_current_layout(size_t *n);
const aidrl_constant_row *aidrl_frozen_constants(size_t *n);
const aidrl_constant_row *aidrl_current_constants(size_t *n);
/* In current_layout.c: one row per struct of the current header. */
const aidrl_struct_end_row *aidrl_current_struct_ends(size_t *n);
/* The entry symbol's name each header declares. */
const char *aidrl_frozen_entry_symbol(void);
const char *aidrl_current_entry_symbol(void);
#ifdef __cplusplus
}
#endif

#endif
