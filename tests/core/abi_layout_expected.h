/* The v1 ABI structs' sizes and member offsets, frozen as built on x86_64
 * (LP64): ABI 1.x may only append members, so no offset may change; a size
 * grows only by a minor's appended members (1.1: aidrl_plant_info's
 * state_start, 136 -> 144 bytes; 1.2: describe_law in aidrl_prior_api, 64 -> 72,
 * describe_policy in aidrl_learner_api, 80 -> 88, and the new description
 * structs).
 * Written as a table of macros that both the C99 and the C++11 checks
 * expand, so the numbers exist once. */
#ifndef AIDRL_TESTS_ABI_LAYOUT_EXPECTED_H
#define AIDRL_TESTS_ABI_LAYOUT_EXPECTED_H

/* CHECK_SIZE(type, bytes), CHECK_OFFSET(type, member, bytes) and
 * CHECK_LAST(type, member) are defined by the includer. CHECK_LAST names
 * the last member of each struct and asserts that the struct ends right
 * after it (no tail padding, so a member appended in a minor always grows
 * sizeof); the reserved0 members exist to make that hold. */
#define AIDRL_V1_LAYOUT                                    \
  CHECK_SIZE(aidrl_param_info, 80)                         \
  CHECK_OFFSET(aidrl_param_info, struct_size, 0)           \
  CHECK_OFFSET(aidrl_param_info, type, 4)                  \
  CHECK_OFFSET(aidrl_param_info, name, 8)                  \
  CHECK_OFFSET(aidrl_param_info, default_value, 16)        \
  CHECK_OFFSET(aidrl_param_info, default_text, 24)         \
  CHECK_OFFSET(aidrl_param_info, min_value, 32)            \
  CHECK_OFFSET(aidrl_param_info, max_value, 40)            \
  CHECK_OFFSET(aidrl_param_info, unit, 48)                 \
  CHECK_OFFSET(aidrl_param_info, doc, 56)                  \
  CHECK_OFFSET(aidrl_param_info, choices, 64)              \
  CHECK_OFFSET(aidrl_param_info, flags, 72)                \
  CHECK_OFFSET(aidrl_param_info, reserved0, 76)            \
  CHECK_LAST(aidrl_param_info, reserved0)                  \
  CHECK_SIZE(aidrl_host, 64)                               \
  CHECK_OFFSET(aidrl_host, abi_minor, 4)                   \
  CHECK_OFFSET(aidrl_host, ctx, 8)                         \
  CHECK_OFFSET(aidrl_host, log, 16)                        \
  CHECK_OFFSET(aidrl_host, param_real, 24)                 \
  CHECK_OFFSET(aidrl_host, param_text, 32)                 \
  CHECK_OFFSET(aidrl_host, param_list, 40)                 \
  CHECK_OFFSET(aidrl_host, monotonic_ns, 48)               \
  CHECK_OFFSET(aidrl_host, stop_requested, 56)             \
  CHECK_LAST(aidrl_host, stop_requested)                   \
  CHECK_SIZE(aidrl_plant_info, 144)                        \
  CHECK_OFFSET(aidrl_plant_info, flags, 4)                 \
  CHECK_OFFSET(aidrl_plant_info, n_state, 8)               \
  CHECK_OFFSET(aidrl_plant_info, n_output, 12)             \
  CHECK_OFFSET(aidrl_plant_info, n_input, 16)              \
  CHECK_OFFSET(aidrl_plant_info, sample_time_s, 24)        \
  CHECK_OFFSET(aidrl_plant_info, input_min, 32)            \
  CHECK_OFFSET(aidrl_plant_info, input_max, 40)            \
  CHECK_OFFSET(aidrl_plant_info, input_safe, 48)           \
  CHECK_OFFSET(aidrl_plant_info, state_min, 56)            \
  CHECK_OFFSET(aidrl_plant_info, state_max, 64)            \
  CHECK_OFFSET(aidrl_plant_info, output_min, 72)           \
  CHECK_OFFSET(aidrl_plant_info, output_max, 80)           \
  CHECK_OFFSET(aidrl_plant_info, state_names, 88)          \
  CHECK_OFFSET(aidrl_plant_info, state_units, 96)          \
  CHECK_OFFSET(aidrl_plant_info, output_names, 104)        \
  CHECK_OFFSET(aidrl_plant_info, output_units, 112)        \
  CHECK_OFFSET(aidrl_plant_info, input_names, 120)         \
  CHECK_OFFSET(aidrl_plant_info, input_units, 128)         \
  CHECK_OFFSET(aidrl_plant_info, state_start, 136)         \
  CHECK_LAST(aidrl_plant_info, state_start)                \
  CHECK_SIZE(aidrl_plant_api, 72)                          \
  CHECK_OFFSET(aidrl_plant_api, create, 8)                 \
  CHECK_OFFSET(aidrl_plant_api, destroy, 16)               \
  CHECK_OFFSET(aidrl_plant_api, last_error, 24)            \
  CHECK_OFFSET(aidrl_plant_api, info, 32)                  \
  CHECK_OFFSET(aidrl_plant_api, reset, 40)                 \
  CHECK_OFFSET(aidrl_plant_api, step, 48)                  \
  CHECK_OFFSET(aidrl_plant_api, safe_stop, 56)             \
  CHECK_OFFSET(aidrl_plant_api, set_param, 64)             \
  CHECK_LAST(aidrl_plant_api, set_param)                   \
  CHECK_SIZE(aidrl_tuning_plant, 72)                       \
  CHECK_OFFSET(aidrl_tuning_plant, ctx, 8)                 \
  CHECK_OFFSET(aidrl_tuning_plant, info, 16)               \
  CHECK_OFFSET(aidrl_tuning_plant, reset, 24)              \
  CHECK_OFFSET(aidrl_tuning_plant, step, 32)               \
  CHECK_OFFSET(aidrl_tuning_plant, n_episodes, 40)         \
  CHECK_OFFSET(aidrl_tuning_plant, episode_steps, 44)      \
  CHECK_OFFSET(aidrl_tuning_plant, setpoints, 48)          \
  CHECK_OFFSET(aidrl_tuning_plant, initial_states, 56)     \
  CHECK_OFFSET(aidrl_tuning_plant, seed, 64)               \
  CHECK_LAST(aidrl_tuning_plant, seed)                     \
  CHECK_SIZE(aidrl_prior_api, 72)                          \
  CHECK_OFFSET(aidrl_prior_api, create, 8)                 \
  CHECK_OFFSET(aidrl_prior_api, destroy, 16)               \
  CHECK_OFFSET(aidrl_prior_api, last_error, 24)            \
  CHECK_OFFSET(aidrl_prior_api, reset, 32)                 \
  CHECK_OFFSET(aidrl_prior_api, compute, 40)               \
  CHECK_OFFSET(aidrl_prior_api, tune, 48)                  \
  CHECK_OFFSET(aidrl_prior_api, get_param, 56)             \
  CHECK_OFFSET(aidrl_prior_api, describe_law, 64)          \
  CHECK_LAST(aidrl_prior_api, describe_law)                \
  CHECK_SIZE(aidrl_prior_law, 96)                          \
  CHECK_OFFSET(aidrl_prior_law, form, 4)                   \
  CHECK_OFFSET(aidrl_prior_law, n_loops, 8)                \
  CHECK_OFFSET(aidrl_prior_law, anti_windup, 12)           \
  CHECK_OFFSET(aidrl_prior_law, pairing, 16)               \
  CHECK_OFFSET(aidrl_prior_law, kp, 24)                    \
  CHECK_OFFSET(aidrl_prior_law, ki, 32)                    \
  CHECK_OFFSET(aidrl_prior_law, u0, 40)                    \
  CHECK_OFFSET(aidrl_prior_law, u_min, 48)                 \
  CHECK_OFFSET(aidrl_prior_law, u_max, 56)                 \
  CHECK_OFFSET(aidrl_prior_law, start_input, 64)           \
  CHECK_OFFSET(aidrl_prior_law, tracking_gain, 72)         \
  CHECK_OFFSET(aidrl_prior_law, sample_time_s, 80)         \
  CHECK_OFFSET(aidrl_prior_law, clamp, 88)                 \
  CHECK_OFFSET(aidrl_prior_law, reserved0, 92)             \
  CHECK_LAST(aidrl_prior_law, reserved0)                   \
  CHECK_SIZE(aidrl_dense_layer, 32)                        \
  CHECK_OFFSET(aidrl_dense_layer, n_in, 4)                 \
  CHECK_OFFSET(aidrl_dense_layer, n_out, 8)                \
  CHECK_OFFSET(aidrl_dense_layer, activation, 12)          \
  CHECK_OFFSET(aidrl_dense_layer, weights, 16)             \
  CHECK_OFFSET(aidrl_dense_layer, bias, 24)                \
  CHECK_LAST(aidrl_dense_layer, bias)                      \
  CHECK_SIZE(aidrl_policy_network, 24)                     \
  CHECK_OFFSET(aidrl_policy_network, n_layers, 4)          \
  CHECK_OFFSET(aidrl_policy_network, layers, 8)            \
  CHECK_OFFSET(aidrl_policy_network, precision, 16)        \
  CHECK_OFFSET(aidrl_policy_network, reserved0, 20)        \
  CHECK_LAST(aidrl_policy_network, reserved0)              \
  CHECK_SIZE(aidrl_learner_config, 32)                     \
  CHECK_OFFSET(aidrl_learner_config, n_obs, 4)             \
  CHECK_OFFSET(aidrl_learner_config, n_action, 8)          \
  CHECK_OFFSET(aidrl_learner_config, residual, 12)         \
  CHECK_OFFSET(aidrl_learner_config, seed, 16)             \
  CHECK_OFFSET(aidrl_learner_config, steps_per_update, 24) \
  CHECK_OFFSET(aidrl_learner_config, reserved0, 28)        \
  CHECK_LAST(aidrl_learner_config, reserved0)              \
  CHECK_SIZE(aidrl_learner_stats, 24)                      \
  CHECK_OFFSET(aidrl_learner_stats, count, 4)              \
  CHECK_OFFSET(aidrl_learner_stats, names, 8)              \
  CHECK_OFFSET(aidrl_learner_stats, values, 16)            \
  CHECK_LAST(aidrl_learner_stats, values)                  \
  CHECK_SIZE(aidrl_learner_api, 88)                        \
  CHECK_OFFSET(aidrl_learner_api, create, 8)               \
  CHECK_OFFSET(aidrl_learner_api, destroy, 16)             \
  CHECK_OFFSET(aidrl_learner_api, last_error, 24)          \
  CHECK_OFFSET(aidrl_learner_api, act, 32)                 \
  CHECK_OFFSET(aidrl_learner_api, observe, 40)             \
  CHECK_OFFSET(aidrl_learner_api, update, 48)              \
  CHECK_OFFSET(aidrl_learner_api, state_size, 56)          \
  CHECK_OFFSET(aidrl_learner_api, save_state, 64)          \
  CHECK_OFFSET(aidrl_learner_api, load_state, 72)          \
  CHECK_OFFSET(aidrl_learner_api, describe_policy, 80)     \
  CHECK_LAST(aidrl_learner_api, describe_policy)           \
  CHECK_SIZE(aidrl_plugin_descriptor, 64)                  \
  CHECK_OFFSET(aidrl_plugin_descriptor, abi_major, 4)      \
  CHECK_OFFSET(aidrl_plugin_descriptor, abi_minor, 8)      \
  CHECK_OFFSET(aidrl_plugin_descriptor, kind, 12)          \
  CHECK_OFFSET(aidrl_plugin_descriptor, name, 16)          \
  CHECK_OFFSET(aidrl_plugin_descriptor, version, 24)       \
  CHECK_OFFSET(aidrl_plugin_descriptor, description, 32)   \
  CHECK_OFFSET(aidrl_plugin_descriptor, n_params, 40)      \
  CHECK_OFFSET(aidrl_plugin_descriptor, params, 48)        \
  CHECK_OFFSET(aidrl_plugin_descriptor, api, 56)           \
  CHECK_LAST(aidrl_plugin_descriptor, api)

#endif /* AIDRL_TESTS_ABI_LAYOUT_EXPECTED_H */
