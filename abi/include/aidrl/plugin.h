/*
 * aidrl plugin ABI, version 1.
 *
 * This header is the whole contract between the aidrl host (the core, the
 * CLI, libaidrl) and a plugin: a shared object that implements one plant, one
 * prior controller or one learner. It is plain C99 and includes only
 * <stddef.h> and <stdint.h>, so a plugin may be written in C, C++ or
 * anything with a C FFI.
 *
 * Shape (after CLAP's single entry and FMI's status guarantees):
 *  - A plugin exports exactly one symbol, aidrl_plugin_entry_v1(). The ABI
 *    major is part of the name, so a host and a plugin of different majors
 *    fail with "symbol not found" instead of misreading each other.
 *  - The entry returns a static descriptor: kind, name, version, description,
 *    the parameter schema and the function table of that kind. All of it is
 *    readable before any instance exists, so a manifest can be validated
 *    without touching hardware.
 *  - Every boundary struct starts with uint32_t struct_size, which its
 *    writer sets to its own sizeof. Structs only grow at the end (a minor
 *    version bump); a reader accepts any struct_size from the 1.0 size up
 *    (AIDRL_<STRUCT>_SIZE_V1_0) and reads a later member only under
 *    AIDRL_STRUCT_HAS(). A reader never writes a struct_size the other side
 *    owns. Every struct ends without tail padding (a reserved member fills
 *    it), so an appended member always changes sizeof. An optional function
 *    is a NULL pointer.
 *  - Instances are opaque, created with the host services (parameter values,
 *    log callback, clock) and destroyed by the host.
 *  - Every call returns an aidrl_status. A failed call leaves a message that
 *    last_error() returns until the next call on the same instance. Before
 *    an instance exists, create() writes its message into a caller buffer.
 *  - Only C scalars, fixed-width integers, double arrays with explicit
 *    lengths and UTF-8 strings cross the boundary. Nothing allocated on one
 *    side is freed on the other. No exception may leave a plugin.
 *
 * Thread and state tags (after CLAP): every function below carries two, the
 * thread it may be called from and the state its instance must be in.
 *  - [any thread]: from any thread, also at the same time as any other call
 *    (the entry, create; reading the descriptor and schema).
 *  - [one call at a time per instance, from any thread]: the host may move an
 *    instance between threads but never calls it concurrently; distinct
 *    instances may run on different threads at once. Plugins keep no global
 *    mutable state.
 *  - [any time while loaded]: between dlopen and dlclose of the plugin.
 *  - [after create]: on an instance create() returned; reset may be called
 *    again at any time.
 *  - [after reset]: on an instance that has had a successful reset; before
 *    it, the call returns AIDRL_E_BAD_STATE with a message.
 *  - [after an exploring act]: only to complete the transition an act() with
 *    explore nonzero began; otherwise AIDRL_E_BAD_STATE with a message.
 *  - [between episodes; takes effect at next reset], [any time after create,
 *    repeatable] and [after create; NULL is a no-op] say what they say.
 * The usual order is create -> (info) -> reset -> step/compute/act ... ->
 * destroy. A host keeps to the tags; a plugin still answers a call out of
 * its state with AIDRL_E_BAD_STATE where a tag says so (the C++ SDK's table
 * wrapper does it for every plugin built on it), and `aidrl check` tests it.
 * What the host lends (aidrl_host, aidrl_tuning_plant) is called by the
 * plugin from within a call into it, on that call's thread.
 */
#ifndef AIDRL_PLUGIN_H
#define AIDRL_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @defgroup abi Plugin ABI
 *  The C interface every aidrl plugin implements.
 *  @{
 */

/** Major version of this ABI. A change of major renames the entry symbol. */
#define AIDRL_ABI_MAJOR 1
/** Minor version of this ABI. Minors only append fields and functions. */
#define AIDRL_ABI_MINOR 2

/** Export attribute for the one entry symbol of a plugin. */
#if defined(_WIN32)
#define AIDRL_PLUGIN_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define AIDRL_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define AIDRL_PLUGIN_EXPORT
#endif

/* ------------------------------------------------------------------------ */
/** @name Reading a struct the other side filled
 *  A struct crosses the boundary with the struct_size its writer was
 *  compiled with, which may be older (smaller) or newer (larger) than the
 *  reader's sizeof. The reader checks struct_size against the 1.0 size of
 *  the struct (the AIDRL_<STRUCT>_SIZE_V1_0 constants below), never against
 *  its own sizeof, and reads a member added after 1.0 only if
 *  AIDRL_STRUCT_HAS() says the writer's struct covers it; otherwise the
 *  member is absent (a NULL function, a default value).
 *  @{ */

/** Bytes from the start of type to the end of member: the smallest
 *  struct_size that covers member. An integer constant expression. */
#define AIDRL_STRUCT_END(type, member) (offsetof(type, member) + sizeof(((type *)0)->member))

/** Nonzero when the struct at ptr, whose writer declared ptr->struct_size,
 *  is large enough to hold member; only then may member be read. For
 *  example, with a member new_member added in 1.1:
 *  `AIDRL_STRUCT_HAS(config, aidrl_learner_config, new_member) ?
 *  config->new_member : its_default`. */
#define AIDRL_STRUCT_HAS(ptr, type, member) ((size_t)(ptr)->struct_size >= AIDRL_STRUCT_END(type, member))

/** @cond */
/* A compile-time check that works in C99 (a negative array size), C11 and
 * C++11 alike; name must be unique in the header. */
#if defined(__cplusplus) && __cplusplus >= 201103L
#define AIDRL_STATIC_ASSERT_(condition, name) static_assert(condition, #name)
#elif defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L
#define AIDRL_STATIC_ASSERT_(condition, name) _Static_assert(condition, #name)
#else
#define AIDRL_STATIC_ASSERT_(condition, name) typedef char aidrl_static_assert_##name[(condition) ? 1 : -1]
#endif

/* Every boundary struct ends with its last member, without tail padding:
 * otherwise a 4-byte member appended in a minor could fit into the padding,
 * leave sizeof unchanged, and a reader could not tell from struct_size
 * whether the writer knew the member. A struct that would end in padding
 * ends with an explicit reserved member instead (written as 0, never read,
 * never given a meaning: new members go after it). Checked on 64-bit
 * targets, where the 1.0 layout is frozen; 32-bit targets lay some structs
 * out differently and rely on struct_size alone. */
#if defined(UINTPTR_MAX) && UINTPTR_MAX == 0xFFFFFFFFFFFFFFFFu
#define AIDRL_ASSERT_NO_TAIL_PADDING_(type, last_member) \
  AIDRL_STATIC_ASSERT_(sizeof(type) == AIDRL_STRUCT_END(type, last_member), type##_has_tail_padding)
#else
#define AIDRL_ASSERT_NO_TAIL_PADDING_(type, last_member) \
  AIDRL_STATIC_ASSERT_(sizeof(type) >= AIDRL_STRUCT_END(type, last_member), type##_is_laid_out)
#endif
/** @endcond */
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Status codes
 *  0 is success, positive values are success with information, negative
 *  values are errors. New codes may be added in later minors: a host treats
 *  an unknown negative code as AIDRL_E_INTERNAL and an unknown positive code
 *  as AIDRL_OK.
 *  @{ */

/** Status returned by every ABI function. */
typedef int32_t aidrl_status;

/** Success. */
#define AIDRL_OK 0
/** Success, but the output was truncated to the capacity given; the call
 *  reports the size it needed. */
#define AIDRL_INCOMPLETE 1

/** The call was rejected and the instance is unchanged; the caller may
 *  retry (e.g. with other arguments). */
#define AIDRL_E_DISCARD (-1)
/** An argument is invalid (NULL where not allowed, wrong length, value out of
 *  range). The instance is unchanged. */
#define AIDRL_E_INVALID_ARG (-2)
/** The call is not allowed in the instance's current state. Unchanged. */
#define AIDRL_E_BAD_STATE (-3)
/** The plugin does not implement this operation. Unchanged. */
#define AIDRL_E_UNSUPPORTED (-4)
/** A version does not match (ABI, file format). Unchanged. */
#define AIDRL_E_VERSION (-5)
/** Input/output failed (file, device). The instance may be used after a
 *  successful reset. */
#define AIDRL_E_IO (-6)
/** A device did not answer in time. The instance may be used after a
 *  successful reset. */
#define AIDRL_E_TIMEOUT (-7)
/** Out of memory. The instance may only be destroyed. */
#define AIDRL_E_NOMEM (-8)
/** Data is malformed or corrupt (bad checksum, bad header). Unchanged. */
#define AIDRL_E_FORMAT (-9)
/** An internal error (a caught exception, a numerical failure). The
 *  instance may only be destroyed. */
#define AIDRL_E_INTERNAL (-10)
/** Unrecoverable: the instance may only be destroyed. A real-time plant
 *  has already left its device at the safe input when it returns this. */
#define AIDRL_E_FATAL (-11)
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Plugin kinds
 *  @{ */
/** The plugin is a plant (a simulator or a real-time device). */
#define AIDRL_KIND_PLANT 1
/** The plugin is a prior (classical feedback) controller. */
#define AIDRL_KIND_PRIOR 2
/** The plugin is a reinforcement learner. */
#define AIDRL_KIND_LEARNER 3
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Log levels
 *  @{ */
/** Detail for developers. */
#define AIDRL_LOG_DEBUG 0
/** Progress a user may want to see. */
#define AIDRL_LOG_INFO 1
/** Something is off but the run goes on. */
#define AIDRL_LOG_WARNING 2
/** A failure; the call that logged it returns an error code. */
#define AIDRL_LOG_ERROR 3
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Parameter schema
 *  Each plugin declares its manifest parameters statically. The host
 *  validates a manifest section against this schema (unknown key, wrong type,
 *  out of range), fills in defaults, and hands the resolved values to
 *  create() through the host services.
 *  @{ */

/** A real number (double). */
#define AIDRL_PARAM_REAL 1
/** An integer (int64_t). */
#define AIDRL_PARAM_INT 2
/** A boolean (read as an integer 0 or 1). */
#define AIDRL_PARAM_BOOL 3
/** A UTF-8 string; with choices set, one of an enumerated list. */
#define AIDRL_PARAM_STRING 4
/** A list of real numbers. */
#define AIDRL_PARAM_REAL_LIST 5
/** A list of integers (read as doubles holding integral values). */
#define AIDRL_PARAM_INT_LIST 6

/** Flag: a simulator plant lets the host change this real parameter between
 *  episodes with set_param() (model ensembles, domain randomisation). */
#define AIDRL_PARAM_FLAG_VARIES 1u
/** Flag: the parameter may be absent from the manifest and has no default;
 *  reading it returns AIDRL_E_DISCARD when unset. */
#define AIDRL_PARAM_FLAG_OPTIONAL 2u
/** Flag [ABI 1.2]: a STRING parameter that names a file. The host resolves
 *  a relative path against the folder of the manifest that sets it (as it
 *  resolves its own paths), so the plugin receives an absolute path; an
 *  empty string stays empty. A host before 1.2 ignores the flag and passes
 *  the text as written. */
#define AIDRL_PARAM_FLAG_PATH 4u

/** One parameter of a plugin's schema. Static; valid while the plugin is
 *  loaded. [any thread] [any time while loaded] */
typedef struct aidrl_param_info {
  /** sizeof(aidrl_param_info) as the plugin was compiled. */
  uint32_t struct_size;
  /** One of AIDRL_PARAM_REAL ... AIDRL_PARAM_INT_LIST. */
  int32_t type;
  /** Manifest key: lower case, digits and '_' only. Unique per plugin. */
  const char *name;
  /** Default of a REAL, INT or BOOL parameter. */
  double default_value;
  /** Default of a STRING or list parameter as manifest text ("tanh",
   *  "128,128,128"); NULL for the scalar types. */
  const char *default_text;
  /** Inclusive lower bound of a number (each element of a list);
   *  -HUGE_VAL for none; 0 for a BOOL. Unused for strings. A bound that must
   *  be excluded (a period > 0) is written as the smallest sensible value. */
  double min_value;
  /** Inclusive upper bound of a number (each element of a list);
   *  HUGE_VAL for none; 1 for a BOOL. Unused for strings. */
  double max_value;
  /** Unit in SI-like notation ("cm", "V", "s", "cm/(V*s)"); "" if none. */
  const char *unit;
  /** One or two sentences for people: what it is and why one changes it. */
  const char *doc;
  /** For an enumerated STRING: the allowed values separated by '|'
   *  ("rk4|euler"); NULL otherwise. */
  const char *choices;
  /** Bitwise OR of AIDRL_PARAM_FLAG_* values. */
  uint32_t flags;
  /** Ends the struct without tail padding; must be 0. */
  uint32_t reserved0;
} aidrl_param_info;
/** The smallest struct_size of an ABI 1.0 aidrl_param_info (up to flags). */
#define AIDRL_PARAM_INFO_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_param_info, flags)
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Host services
 *  @{ */

/** What the host offers a plugin instance. Passed to create(); the pointer
 *  and everything it points to stay valid until the instance is destroyed.
 *  Every member is safe to call from the thread that uses the instance. */
typedef struct aidrl_host {
  /** sizeof(aidrl_host) as the host was compiled. */
  uint32_t struct_size;
  /** The ABI minor both sides use: the lower of host and plugin. */
  uint32_t abi_minor;
  /** Opaque host context; pass it back as the first argument. */
  void *ctx;
  /** Logs one preformatted UTF-8 message (no trailing newline needed). Never
   *  re-enters the plugin. */
  void (*log)(void *ctx, int32_t level, const char *message);
  /** Reads a REAL, INT or BOOL parameter's resolved value into *value.
   *  AIDRL_E_DISCARD for a name without a value (unknown, or an optional
   *  parameter left unset); AIDRL_E_INVALID_ARG for a non-scalar type. */
  aidrl_status (*param_real)(void *ctx, const char *name, double *value);
  /** Copies a STRING parameter (NUL-terminated) into buf of capacity cap.
   *  *needed (may be NULL) receives the length without the NUL. Returns
   *  AIDRL_INCOMPLETE when cap is too small; errors as for param_real. */
  aidrl_status (*param_text)(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed);
  /** Copies a list parameter into values of capacity cap; *count receives
   *  the list's length. AIDRL_INCOMPLETE when cap is too small. */
  aidrl_status (*param_list)(void *ctx, const char *name, double *values, uint32_t cap, uint32_t *count);
  /** Monotonic clock in nanoseconds (for real-time pacing). */
  int64_t (*monotonic_ns)(void *ctx);
  /** Nonzero once the user asked the run to stop (Ctrl-C, a stop request
   *  from the C API). Long blocking operations poll it and return early. */
  int32_t (*stop_requested)(void *ctx);
} aidrl_host;
/** The smallest struct_size of an ABI 1.0 aidrl_host (up to stop_requested). */
#define AIDRL_HOST_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_host, stop_requested)
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Plants
 *  A plant maps an input vector u to the next state x and output y once per
 *  sample period. Simulators can be reset to any state; real-time devices
 *  cannot ("start from whatever state the system is in").
 *  @{ */

/** Opaque plant instance, defined by the plugin. */
typedef struct aidrl_plant aidrl_plant;

/** Flag: a simulator; reset() accepts a given initial state. */
#define AIDRL_PLANT_FLAG_SIMULATOR 1u
/** Flag: a real-time device; step() blocks until the next sample instant,
 *  reset() must be called without a state and reports the measured one, and
 *  the host puts a safety supervisor between controller and plant. */
#define AIDRL_PLANT_FLAG_REALTIME 2u

/** Sizes, ranges and names of a plant instance. Owned by the instance,
 *  valid until it is destroyed; arrays have the lengths given here. */
typedef struct aidrl_plant_info {
  /** sizeof(aidrl_plant_info) as the plugin was compiled. */
  uint32_t struct_size;
  /** Bitwise OR of AIDRL_PLANT_FLAG_* values. */
  uint32_t flags;
  /** Length of the state vector x. */
  uint32_t n_state;
  /** Length of the output vector y. */
  uint32_t n_output;
  /** Length of the input vector u. */
  uint32_t n_input;
  /** Sample period in seconds. */
  double sample_time_s;
  /** Lower bound of each input (n_input); the plant saturates to it. */
  const double *input_min;
  /** Upper bound of each input (n_input); the plant saturates to it. */
  const double *input_max;
  /** The input that leaves the process safe (n_input), e.g. pump off. */
  const double *input_safe;
  /** Nominal lower value of each state (n_state), used to normalise
   *  observations and to draw random initial states. */
  const double *state_min;
  /** Nominal upper value of each state (n_state). */
  const double *state_max;
  /** Nominal lower value of each output (n_output); set points are drawn
   *  in the output ranges unless the manifest says otherwise. */
  const double *output_min;
  /** Nominal upper value of each output (n_output). */
  const double *output_max;
  /** Name of each state (n_state), e.g. "x1". */
  const char *const *state_names;
  /** Unit of each state (n_state), e.g. "cm". */
  const char *const *state_units;
  /** Name of each output (n_output). */
  const char *const *output_names;
  /** Unit of each output (n_output). */
  const char *const *output_units;
  /** Name of each input (n_input). */
  const char *const *input_names;
  /** Unit of each input (n_input). */
  const char *const *input_units;
  /** [ABI 1.1] The nominal start state (n_state): where a tracking run, a
   *  simulation or a report starts when the manifest names no start state,
   *  e.g. empty tanks or ambient temperature. Read only from a simulator (a
   *  real-time device measures its start). NULL, or a 1.0 plugin: the middle
   *  of each nominal state range [state_min, state_max]. */
  const double *state_start;
} aidrl_plant_info;
/** The smallest struct_size of an ABI 1.0 aidrl_plant_info (up to input_units). */
#define AIDRL_PLANT_INFO_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_plant_info, input_units)
/** The smallest struct_size of an ABI 1.1 aidrl_plant_info (up to state_start). */
#define AIDRL_PLANT_INFO_SIZE_V1_1 AIDRL_STRUCT_END(aidrl_plant_info, state_start)

/** Function table of a plant plugin. */
typedef struct aidrl_plant_api {
  /** sizeof(aidrl_plant_api) as the plugin was compiled. */
  uint32_t struct_size;
  /** [any thread] Creates an instance from the resolved parameters read
   *  through host. On failure returns an error, leaves *out NULL and writes a
   *  message of at most err_cap bytes (NUL included) into err. On success err
   *  is left as it was: a host reads it only after a failure. */
  aidrl_status (*create)(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap);
  /** [one call at a time per instance, from any thread] [after create; NULL is a no-op]
   *  Destroys an instance; a real-time plant first applies the safe input. */
  void (*destroy)(aidrl_plant *plant);
  /** [one call at a time per instance, from any thread] [after create]
   *  The message of the last failed call on this instance, or "". Valid
   *  until the next call on the instance. */
  const char *(*last_error)(aidrl_plant *plant);
  /** [one call at a time per instance, from any thread] [after create]
   *  The instance's sizes, ranges and names (never NULL after create). */
  const aidrl_plant_info *(*info)(aidrl_plant *plant);
  /** [one call at a time per instance, from any thread] [after create]
   *  Starts an episode. seed drives every random draw of the episode
   *  (process noise, a random initial state). x0 (length nx = n_state) is the
   *  initial state, or NULL (nx is then ignored; pass 0): a simulator then
   *  draws one uniformly in its nominal state range; a real-time device
   *  measures it. The state and
   *  output actually started from are written to x (n_state) and y
   *  (n_output). A real-time plant returns AIDRL_E_INVALID_ARG for x0 != NULL. */
  aidrl_status (*reset)(aidrl_plant *plant, uint64_t seed, const double *x0, uint32_t nx, double *x,
                        double *y);
  /** [one call at a time per instance, from any thread] [after reset]
   *  Applies u (nu = n_input) for one sample period. Writes the next state x
   *  (n_state), the output y (n_output) and the input actually applied after
   *  saturation u_applied (n_input). */
  aidrl_status (*step)(aidrl_plant *plant, const double *u, uint32_t nu, double *x, double *y,
                       double *u_applied);
  /** [one call at a time per instance, from any thread] [any time after create, repeatable]
   *  Optional (NULL): puts a real device into its safe state now (pump off).
   *  Called by the host on every exit path; must be safe to call repeatedly. */
  aidrl_status (*safe_stop)(aidrl_plant *plant);
  /** [one call at a time per instance, from any thread] [between episodes; takes effect at next reset]
   *  Optional (NULL): sets a REAL parameter flagged AIDRL_PARAM_FLAG_VARIES. */
  aidrl_status (*set_param)(aidrl_plant *plant, const char *name, double value);
} aidrl_plant_api;
/** The smallest struct_size of an ABI 1.0 aidrl_plant_api (up to set_param). */
#define AIDRL_PLANT_API_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_plant_api, set_param)
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Describing a controller for export [ABI 1.2]
 *  A prior's law and a learner's deterministic policy, described in a small
 *  fixed vocabulary so that the host can write the whole controller out as
 *  code that runs without aidrl (`aidrl export`: C, MATLAB, ONNX). A
 *  plugin whose controller does not fit the vocabulary leaves the function
 *  NULL, or answers AIDRL_E_UNSUPPORTED for a configuration that does not
 *  fit; the host then refuses the export and says why.
 *
 *  In both structs the host owns the struct and sets struct_size (as for
 *  aidrl_learner_stats); the plugin writes only the members the host's
 *  struct_size covers and never writes struct_size. The arrays the plugin
 *  points to are its own and stay valid until the next call on the
 *  instance.
 *  @{ */

/** Form of a prior law: one PI loop per input, the pi_controller's law
 *  (a P prior is the same form with ki = 0). Per loop k, driven by output
 *  j = pairing[k], with e = r_j - y_j and sample period Ts:
 *
 *      w = kp*e + q + ki*Ts*e + u0
 *
 *  where q is the loop's integral term (input unit, 0 after reset) and the
 *  output v is w with q += ki*Ts*e, except as anti_windup says. With
 *  ki = 0 the loop is v = kp*e + q + u0 whatever the scheme, and q keeps
 *  its value (0, or what a bumpless start set). */
#define AIDRL_LAW_PI_LOOPS 1

/** Anti-windup: plain integration. */
#define AIDRL_ANTI_WINDUP_NONE 0
/** Anti-windup: the step's integration is skipped (v = kp*e + q + u0)
 *  when w > u_max and ki*Ts*e > 0, or w < u_min and ki*Ts*e < 0. */
#define AIDRL_ANTI_WINDUP_CONDITIONAL 1
/** Anti-windup: back-calculation, implicit Euler. Inside [u_min, u_max]
 *  as NONE; beyond a bound b, with a = tracking_gain*Ts,
 *  v = (w + a*b)/(1 + a) and q = v - kp*e - u0. */
#define AIDRL_ANTI_WINDUP_BACK_CALCULATION 2

/** A prior's law. Written by describe_law(). */
typedef struct aidrl_prior_law {
  /** sizeof(aidrl_prior_law) as the host was compiled. */
  uint32_t struct_size;
  /** AIDRL_LAW_PI_LOOPS. */
  int32_t form;
  /** Number of loops: one per input (= n_input = n_output). */
  uint32_t n_loops;
  /** One of AIDRL_ANTI_WINDUP_*. */
  int32_t anti_windup;
  /** Per loop k: the index of the output whose error drives input k
   *  (integral values in doubles, as an INT_LIST parameter). */
  const double *pairing;
  /** Per loop: proportional gain (input unit per output unit). */
  const double *kp;
  /** Per loop: integral gain (input unit per output unit and second). */
  const double *ki;
  /** Per loop: output at zero error and empty integrator (input unit). */
  const double *u0;
  /** Per loop: the bounds anti-windup and clamping compare with (the
   *  plant's input bounds; +-HUGE_VAL when neither is in use). */
  const double *u_min;
  /** Per loop: upper bound, as u_min. */
  const double *u_max;
  /** Per loop, or NULL: a bumpless start. The first step after reset
   *  outputs start_input[k] and sets q = start_input[k] - kp*e - u0. */
  const double *start_input;
  /** Back-calculation tracking gain (1/s); unused by the other schemes. */
  double tracking_gain;
  /** Sample period Ts the law integrates with (s). */
  double sample_time_s;
  /** Nonzero: v is clamped to [u_min, u_max] before it is output. */
  int32_t clamp;
  /** Ends the struct without tail padding; must be 0. */
  uint32_t reserved0;
} aidrl_prior_law;
/** The smallest struct_size of an ABI 1.2 aidrl_prior_law (up to clamp). */
#define AIDRL_PRIOR_LAW_SIZE_V1_2 AIDRL_STRUCT_END(aidrl_prior_law, clamp)

/** Activation: out = in. */
#define AIDRL_ACTIVATION_IDENTITY 0
/** Activation: out = tanh(in). */
#define AIDRL_ACTIVATION_TANH 1
/** Activation: out = max(in, 0). */
#define AIDRL_ACTIVATION_RELU 2

/** Arithmetic of a policy's act(): single precision (float32 weights and
 *  sums; the values in the description are exact floats). */
#define AIDRL_PRECISION_FLOAT32 1
/** Arithmetic of a policy's act(): double precision. */
#define AIDRL_PRECISION_FLOAT64 2

/** One dense layer of a policy network: out = activation(W*in + b).
 *  Written and owned by the learner, which sets struct_size. */
typedef struct aidrl_dense_layer {
  /** sizeof(aidrl_dense_layer) as the plugin was compiled. */
  uint32_t struct_size;
  /** Inputs of the layer. */
  uint32_t n_in;
  /** Outputs of the layer. */
  uint32_t n_out;
  /** One of AIDRL_ACTIVATION_*. */
  int32_t activation;
  /** W, n_out x n_in, row-major (weights[o*n_in + i]). */
  const double *weights;
  /** b, n_out values. */
  const double *bias;
} aidrl_dense_layer;
/** The smallest struct_size of an ABI 1.2 aidrl_dense_layer (up to bias). */
#define AIDRL_DENSE_LAYER_SIZE_V1_2 AIDRL_STRUCT_END(aidrl_dense_layer, bias)

/** A learner's deterministic action (act() with explore zero) as a chain
 *  of dense layers from the observation (n_obs) to the action (n_action).
 *  Written by describe_policy(). */
typedef struct aidrl_policy_network {
  /** sizeof(aidrl_policy_network) as the host was compiled. */
  uint32_t struct_size;
  /** Number of layers (at least 1). */
  uint32_t n_layers;
  /** n_layers pointers to layers, input first; each layer's n_in is the
   *  previous layer's n_out (the first: n_obs; the last's n_out: n_action). */
  const aidrl_dense_layer *const *layers;
  /** One of AIDRL_PRECISION_*: the arithmetic act() uses. */
  int32_t precision;
  /** Ends the struct without tail padding; must be 0. */
  uint32_t reserved0;
} aidrl_policy_network;
/** The smallest struct_size of an ABI 1.2 aidrl_policy_network (up to
 *  precision). */
#define AIDRL_POLICY_NETWORK_SIZE_V1_2 AIDRL_STRUCT_END(aidrl_policy_network, precision)
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Priors
 *  A prior maps the plant's state, output and set point to an input. It is
 *  the classical part of the controller; a residual learner adds to it.
 *  @{ */

/** Opaque prior instance, defined by the plugin. */
typedef struct aidrl_prior aidrl_prior;

/** A simulation plant the host lends to a prior for tuning. Everything stays
 *  valid for the duration of the tune() call only. */
typedef struct aidrl_tuning_plant {
  /** sizeof(aidrl_tuning_plant) as the host was compiled. */
  uint32_t struct_size;
  /** Opaque host context; pass it back as the first argument. */
  void *ctx;
  /** The simulator's sizes and ranges. */
  const aidrl_plant_info *info;
  /** Resets the simulator to x0 (n_state); writes x and y. seed drives the
   *  plant's noise; by convention a tuner passes seed + episode index, so
   *  every evaluation of the cost sees the same noise. */
  aidrl_status (*reset)(void *ctx, uint64_t seed, const double *x0, double *x, double *y);
  /** One sample period with input u (n_input); writes x, y, u_applied. */
  aidrl_status (*step)(void *ctx, const double *u, double *x, double *y, double *u_applied);
  /** Number of tuning episodes (fixed and seeded by the host). */
  uint32_t n_episodes;
  /** Steps per tuning episode. */
  uint32_t episode_steps;
  /** Set point of each episode, n_episodes x n_output, row-major. */
  const double *setpoints;
  /** Initial state of each episode, n_episodes x n_state, row-major. */
  const double *initial_states;
  /** Seed for any random choice the tuner makes. */
  uint64_t seed;
} aidrl_tuning_plant;
/** The smallest struct_size of an ABI 1.0 aidrl_tuning_plant (up to seed). */
#define AIDRL_TUNING_PLANT_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_tuning_plant, seed)
/* The cost a tuner minimises is its own choice (documented in its schema);
 * the host reports mean |r - y| per step before and after. tune() returns
 * AIDRL_OK with the best gains found also when it stopped early on a stop
 * request. */

/** Function table of a prior plugin. */
typedef struct aidrl_prior_api {
  /** sizeof(aidrl_prior_api) as the plugin was compiled. */
  uint32_t struct_size;
  /** [any thread] Creates an instance for a plant with the given info (valid
   *  until the prior is destroyed). Errors as for aidrl_plant_api::create. */
  aidrl_status (*create)(const aidrl_host *host, const aidrl_plant_info *plant, aidrl_prior **out, char *err,
                         uint32_t err_cap);
  /** [one call at a time per instance, from any thread] [after create; NULL is a no-op]
   *  Destroys an instance. */
  void (*destroy)(aidrl_prior *prior);
  /** [one call at a time per instance, from any thread] [after create]
   *  The message of the last failed call, or "". Valid until the next call. */
  const char *(*last_error)(aidrl_prior *prior);
  /** [one call at a time per instance, from any thread] [after create]
   *  Starts an episode: clears internal state (integrators, filters). */
  aidrl_status (*reset)(aidrl_prior *prior);
  /** [one call at a time per instance, from any thread] [after create]
   *  Computes the input u (nu = n_input) from state x (nx = n_state), output
   *  y (ny = n_output) and set point r (nr = n_output). u is not saturated
   *  by the prior unless its own logic needs it (anti-windup). */
  aidrl_status (*compute)(aidrl_prior *prior, const double *x, uint32_t nx, const double *y, uint32_t ny,
                          const double *r, uint32_t nr, double *u, uint32_t nu);
  /** [one call at a time per instance, from any thread] [after create]
   *  Optional (NULL): tunes the prior's gains on the lent simulation plant.
   *  Logs its progress through the host; the new gains replace the old. */
  aidrl_status (*tune)(aidrl_prior *prior, const aidrl_tuning_plant *plant);
  /** [one call at a time per instance, from any thread] [after create]
   *  Optional (NULL): reads the current value of a REAL parameter (e.g. a
   *  gain after tune()), so the host can write it back into a manifest. */
  aidrl_status (*get_param)(aidrl_prior *prior, const char *name, double *value);
  /** [ABI 1.2] [one call at a time per instance, from any thread] [after create]
   *  Optional (NULL): describes the law compute() runs with the gains in
   *  use (after tune(), the tuned ones) into *law, for export. The law must
   *  reproduce compute() from reset on. AIDRL_E_UNSUPPORTED when this
   *  configuration has no description. The instance is unchanged. */
  aidrl_status (*describe_law)(aidrl_prior *prior, aidrl_prior_law *law);
} aidrl_prior_api;
/** The smallest struct_size of an ABI 1.0 aidrl_prior_api (up to get_param). */
#define AIDRL_PRIOR_API_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_prior_api, get_param)
/** The smallest struct_size of an ABI 1.2 aidrl_prior_api (up to describe_law). */
#define AIDRL_PRIOR_API_SIZE_V1_2 AIDRL_STRUCT_END(aidrl_prior_api, describe_law)
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Learners
 *  A learner maps observations to actions, collects experience while it
 *  explores, and improves itself in update(). The host owns the loop
 *  (Algorithm 1 of the paper): act, step the plant, observe, and update
 *  after every M episodes.
 *  @{ */

/** Opaque learner instance, defined by the plugin. */
typedef struct aidrl_learner aidrl_learner;

/** What the host tells a learner at creation, besides its parameters. */
typedef struct aidrl_learner_config {
  /** sizeof(aidrl_learner_config) as the host was compiled. */
  uint32_t struct_size;
  /** Length of an observation vector. */
  uint32_t n_obs;
  /** Length of an action vector. */
  uint32_t n_action;
  /** Nonzero when the action is a residual on top of a prior controller
   *  (the learner should then start from a zero mean action). */
  int32_t residual;
  /** Seed of every random draw the learner makes (initialisation,
   *  exploration, minibatch order). */
  uint64_t seed;
  /** Number of transitions the host will collect between two update()
   *  calls, so the learner can size its buffers once. */
  uint32_t steps_per_update;
  /** Ends the struct without tail padding; must be 0. */
  uint32_t reserved0;
} aidrl_learner_config;
/** The smallest struct_size of an ABI 1.0 aidrl_learner_config (up to
 *  steps_per_update). */
#define AIDRL_LEARNER_CONFIG_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_learner_config, steps_per_update)

/** Named statistics of one update. The host owns the struct and sets
 *  struct_size; the plugin never writes struct_size and writes only the
 *  members it covers (AIDRL_STRUCT_HAS). The
 *  arrays it points to are owned by the learner, valid until the next call. */
typedef struct aidrl_learner_stats {
  /** sizeof(aidrl_learner_stats) as the host was compiled. */
  uint32_t struct_size;
  /** Number of statistics. */
  uint32_t count;
  /** Name of each statistic ("policy_loss", "entropy", ...), snake case;
   *  the same names in the same order after every update. */
  const char *const *names;
  /** Value of each statistic. */
  const double *values;
} aidrl_learner_stats;
/** The smallest struct_size of an ABI 1.0 aidrl_learner_stats (up to values). */
#define AIDRL_LEARNER_STATS_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_learner_stats, values)

/** Function table of a learner plugin. */
typedef struct aidrl_learner_api {
  /** sizeof(aidrl_learner_api) as the plugin was compiled. */
  uint32_t struct_size;
  /** [any thread] Creates an instance. Errors as for
   *  aidrl_plant_api::create. */
  aidrl_status (*create)(const aidrl_host *host, const aidrl_learner_config *config, aidrl_learner **out,
                         char *err, uint32_t err_cap);
  /** [one call at a time per instance, from any thread] [after create; NULL is a no-op]
   *  Destroys an instance. */
  void (*destroy)(aidrl_learner *learner);
  /** [one call at a time per instance, from any thread] [after create]
   *  The message of the last failed call, or "". Valid until the next call. */
  const char *(*last_error)(aidrl_learner *learner);
  /** [one call at a time per instance, from any thread] [after create]
   *  Computes an action (na = n_action) for observation obs (no = n_obs).
   *  With explore nonzero the action is sampled and the learner remembers
   *  whatever it needs of the transition's start (obs, action, its
   *  log-probability) until the matching observe(); with explore zero it is
   *  the deterministic (mean) action and nothing is remembered. A transition
   *  left open (an episode aborted by a plant error) is dropped by the next
   *  exploring act() or by update(). */
  aidrl_status (*act)(aidrl_learner *learner, const double *obs, uint32_t no, int32_t explore, double *action,
                      uint32_t na);
  /** [one call at a time per instance, from any thread] [after an exploring act]
   *  Completes the transition begun by the last exploring act(): the reward,
   *  the next observation (no = n_obs), whether the episode ended by reaching
   *  a terminal state (terminated: no bootstrap) or by a time limit
   *  (truncated: bootstrap from next_obs). */
  aidrl_status (*observe)(aidrl_learner *learner, double reward, const double *next_obs, uint32_t no,
                          int32_t terminated, int32_t truncated);
  /** [one call at a time per instance, from any thread] [after create]
   *  Improves the learner from the transitions collected since the last
   *  update and forgets them. Fills *stats (may be NULL). */
  aidrl_status (*update)(aidrl_learner *learner, aidrl_learner_stats *stats);
  /** [one call at a time per instance, from any thread] [after create]
   *  Size in bytes of the complete learner state as save_state() writes it. */
  aidrl_status (*state_size)(aidrl_learner *learner, uint64_t *bytes);
  /** [one call at a time per instance, from any thread] [after create]
   *  Writes the complete state (weights, optimiser moments, generator state)
   *  into buf of capacity cap; *written receives the bytes written. The blob
   *  carries its own format version (and may carry its own checksum); the
   *  host adds the file header, a checksum of the whole file and the atomic
   *  write. */
  aidrl_status (*save_state)(aidrl_learner *learner, void *buf, uint64_t cap, uint64_t *written);
  /** [one call at a time per instance, from any thread] [after create]
   *  Replaces the complete state with one written by save_state(). A blob of
   *  another format version gives AIDRL_E_VERSION, a malformed one
   *  AIDRL_E_FORMAT; the instance is then unchanged. */
  aidrl_status (*load_state)(aidrl_learner *learner, const void *buf, uint64_t len);
  /** [ABI 1.2] [one call at a time per instance, from any thread] [after create]
   *  Optional (NULL): describes the deterministic action (act() with
   *  explore zero) with the current weights into *policy, for export.
   *  AIDRL_E_UNSUPPORTED when this configuration has no description. The
   *  instance is unchanged. */
  aidrl_status (*describe_policy)(aidrl_learner *learner, aidrl_policy_network *policy);
} aidrl_learner_api;
/** The smallest struct_size of an ABI 1.0 aidrl_learner_api (up to load_state). */
#define AIDRL_LEARNER_API_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_learner_api, load_state)
/** The smallest struct_size of an ABI 1.2 aidrl_learner_api (up to
 *  describe_policy). */
#define AIDRL_LEARNER_API_SIZE_V1_2 AIDRL_STRUCT_END(aidrl_learner_api, describe_policy)
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Entry point
 *  @{ */

/** What a plugin's entry returns. Static; valid while the plugin is loaded.
 *  [any thread] [any time while loaded] */
typedef struct aidrl_plugin_descriptor {
  /** sizeof(aidrl_plugin_descriptor) as the plugin was compiled. */
  uint32_t struct_size;
  /** AIDRL_ABI_MAJOR the plugin was built against. */
  uint32_t abi_major;
  /** AIDRL_ABI_MINOR the plugin implements. */
  uint32_t abi_minor;
  /** One of AIDRL_KIND_PLANT, AIDRL_KIND_PRIOR, AIDRL_KIND_LEARNER. */
  int32_t kind;
  /** The name manifests use ("double_tank"): lower case, digits and '_'. */
  const char *name;
  /** The plugin's own version, "MAJOR.MINOR.PATCH". */
  const char *version;
  /** One line for people: what the plugin is. */
  const char *description;
  /** Number of parameters in params. */
  uint32_t n_params;
  /** The parameter schema: n_params pointers (pointers, so that the struct
   *  may grow without changing the array's stride). */
  const aidrl_param_info *const *params;
  /** The function table: an aidrl_plant_api, aidrl_prior_api or
   *  aidrl_learner_api according to kind. */
  const void *api;
} aidrl_plugin_descriptor;
/** The smallest struct_size of an ABI 1.0 aidrl_plugin_descriptor (up to api). */
#define AIDRL_PLUGIN_DESCRIPTOR_SIZE_V1_0 AIDRL_STRUCT_END(aidrl_plugin_descriptor, api)

/** @cond */
/* No struct ends in tail padding (see AIDRL_ASSERT_NO_TAIL_PADDING_): each
 * names its last member. */
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_param_info, reserved0);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_host, stop_requested);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_plant_info, state_start);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_plant_api, set_param);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_tuning_plant, seed);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_prior_law, reserved0);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_dense_layer, bias);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_policy_network, reserved0);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_prior_api, describe_law);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_learner_config, reserved0);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_learner_stats, values);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_learner_api, describe_policy);
AIDRL_ASSERT_NO_TAIL_PADDING_(aidrl_plugin_descriptor, api);
/** @endcond */

/** Type of the entry function, for dlsym(). */
typedef const aidrl_plugin_descriptor *(*aidrl_plugin_entry_fn)(uint32_t host_abi_minor);

/** Name of the entry symbol of ABI major 1. */
#define AIDRL_PLUGIN_ENTRY_SYMBOL "aidrl_plugin_entry_v1"

/** The one symbol a plugin exports. host_abi_minor is the host's
 *  AIDRL_ABI_MINOR; a plugin may use it to leave out what an older host
 *  cannot read. Returns NULL if the plugin cannot serve that host.
 *  [any thread] [any time while loaded] */
AIDRL_PLUGIN_EXPORT const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor);

/** @} */

/** @} */ /* end of group abi */

#ifdef __cplusplus
}
#endif

#endif /* AIDRL_PLUGIN_H */
