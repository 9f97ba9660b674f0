/*
 * aidrl host C API, version 1.2 (libaidrl).
 *
 * Drive the aidrl toolkit from C, MATLAB (loadlibrary/calllib or MEX),
 * Octave (MEX) or any language with a C FFI: open a session from a
 * manifest, train it in bounded slices, evaluate it, compute control inputs
 * for a loop the caller owns, and save or load checkpoints.
 *
 * Shape (after SQLite's C API):
 *  - A session is a uint64_t handle taken from a registry, never a pointer:
 *    a stale or zero handle gives AIDRL_E_INVALID_HANDLE, never a crash.
 *    Handles are not reused within a process. aidrl_close(0) is a no-op.
 *  - Every function returns an int32_t status (the codes of plugin.h plus the
 *    host codes below) and writes results through pointers. The one
 *    exception is aidrl_status_text(), which returns static text.
 *  - After a failed call the message is read with aidrl_errmsg() into a
 *    caller buffer with a capacity, and the length it needs.
 *  - Arrays are owned by the caller and passed with their length or
 *    capacity. Nothing the library allocates is freed by the caller.
 *  - No callbacks: log messages wait in a bounded queue inside the session
 *    (aidrl_log_pop), and long training is a loop of aidrl_train() calls,
 *    so MATLAB stays responsive and can be interrupted between calls. (A
 *    C-only progress callback lives in aidrl_callbacks.h.)
 *
 * Written so that MATLAB's loadlibrary parses it: plain C89-compatible C, an
 * include guard, only <stdint.h>, a guarded extern "C", an export macro that
 * is empty unless the library build defines it, fixed-width types, no
 * function-pointer types, unions, bit fields, variadic functions or structs.
 *
 * Threading: calls on one handle are serialised by the library; use a
 * handle from one thread at a time. aidrl_request_stop(), aidrl_progress()
 * and aidrl_log_pop() may be called from any thread at any time, also while
 * aidrl_train() runs on another. Different handles are independent.
 */
#ifndef AIDRL_H
#define AIDRL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @defgroup capi Host C API
 *  The C interface of libaidrl for MATLAB, Octave and C programs.
 *  @{
 */

/** Export attribute of the API functions. Empty for every user of this
 *  header (MATLAB's parser must never see a compiler attribute); the library
 *  build defines it to the visibility attribute. */
#ifndef AIDRL_API
#define AIDRL_API
#endif

/** Major version of this C API. A change of major removes or changes a
 *  function; check it against aidrl_api_version() at run time. */
#define AIDRL_C_API_MAJOR 1
/** Minor version of this C API. Minors only add functions and codes. */
#define AIDRL_C_API_MINOR 2

/* ------------------------------------------------------------------------ */
/** @name Status codes
 *  The values of plugin.h's codes, repeated here so that this header stands
 *  alone (the library checks at compile time that they agree). 0 is
 *  success, positive values are success with information, negative values
 *  are errors. Codes only the host API returns start at 100 and -100, so
 *  plugin.h can add codes of its own without a clash. Treat an unknown
 *  negative code as an error and an unknown positive code as success.
 *  @{ */

/** Success. */
#define AIDRL_OK 0
/** Success, but text was truncated to the capacity given; the call reports
 *  the length it needed. */
#define AIDRL_INCOMPLETE 1
/** The call was rejected and nothing changed; it may be retried. */
#define AIDRL_E_DISCARD (-1)
/** An argument is invalid (NULL where not allowed, wrong length, a value
 *  out of range, a manifest error). Nothing changed. */
#define AIDRL_E_INVALID_ARG (-2)
/** The call is not allowed in the session's current state. Nothing
 *  changed. */
#define AIDRL_E_BAD_STATE (-3)
/** The session cannot do this (e.g. train without a [learner]). */
#define AIDRL_E_UNSUPPORTED (-4)
/** A version does not match (plugin ABI, checkpoint format). */
#define AIDRL_E_VERSION (-5)
/** Input/output failed (a file, a device, a plugin that cannot be loaded). */
#define AIDRL_E_IO (-6)
/** A device did not answer in time. */
#define AIDRL_E_TIMEOUT (-7)
/** Out of memory. The session may only be closed. */
#define AIDRL_E_NOMEM (-8)
/** Data is malformed (a checkpoint or evaluation file). Nothing changed. */
#define AIDRL_E_FORMAT (-9)
/** An internal error (a caught exception, a numerical failure). The
 *  session may only be closed. */
#define AIDRL_E_INTERNAL (-10)
/** Unrecoverable; a real device has been left at its safe input. The
 *  session may only be closed. */
#define AIDRL_E_FATAL (-11)

/** The handle is zero, closed, or was never opened. Nothing changed. */
#define AIDRL_E_INVALID_HANDLE (-100)
/** aidrl_train(): training has reached [training] total_steps. */
#define AIDRL_DONE 100
/** aidrl_train(): returned early because aidrl_request_stop() was called;
 *  call aidrl_train() again to continue. */
#define AIDRL_STOPPED 101
/** aidrl_log_pop(): the log queue is empty. */
#define AIDRL_EMPTY 102
/** @} */

/** @name Log levels
 *  The levels of plugin.h, as aidrl_log_pop() reports them.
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
/** @name Version and status text
 *  @{ */

/** The library's package version (e.g. 0.1.0). Any pointer may be NULL.
 *  @return AIDRL_OK. */
AIDRL_API int32_t aidrl_version(uint32_t *major, uint32_t *minor, uint32_t *patch);

/** The versions the library implements: this C API (compare with
 *  AIDRL_C_API_MAJOR/MINOR, the header you compiled against) and the plugin
 *  ABI it hosts. Any pointer may be NULL.
 *  @return AIDRL_OK. */
AIDRL_API int32_t aidrl_api_version(uint32_t *c_api_major, uint32_t *c_api_minor, uint32_t *plugin_abi_major,
                                    uint32_t *plugin_abi_minor);

/** Static text naming a status code, e.g. "AIDRL_E_INVALID_HANDLE (invalid
 *  handle)"; "unknown status" for a code it does not know. The only
 *  function that returns something other than a status: it cannot fail,
 *  and the text is never freed. */
AIDRL_API const char *aidrl_status_text(int32_t code);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Sessions
 *  @{ */

/** Opens a session from the manifest file at manifest_path (UTF-8):
 *  validates every section, loads the plugins (searched in the folders of
 *  the manifest's [plugins] path, AIDRL_PLUGIN_PATH, the build tree and the
 *  install prefix; never the manifest's own folder unless [plugins] path
 *  names it; a plugin in a folder others can write is refused) and
 *  creates the plant, prior and learner.
 *  @param manifest_path path of a TOML manifest.
 *  @param out_handle receives the new handle, or 0 on failure.
 *  @return AIDRL_OK, or an error; the message is then read with
 *  aidrl_errmsg(0, ...) on the same thread (there is no handle to close). */
AIDRL_API int32_t aidrl_open_file(const char *manifest_path, uint64_t *out_handle);

/** Opens a session from manifest text, as if it were a file in folder
 *  base_dir (relative paths in it, such as the evaluation episodes and the
 *  folders of its [plugins] path, start there).
 *  @param manifest_text the TOML text (UTF-8, NUL-terminated).
 *  @param base_dir folder the text is taken to live in; NULL or "" for the
 *  current directory.
 *  @param out_handle receives the new handle, or 0 on failure.
 *  @return as aidrl_open_file(). */
AIDRL_API int32_t aidrl_open_text(const char *manifest_text, const char *base_dir, uint64_t *out_handle);

/** Closes a session: destroys its instances (a real device is left at its
 *  safe input) and frees everything. The handle is invalid afterwards.
 *  If another thread is inside a call on the handle, that call finishes
 *  first. aidrl_close(0) is a no-op.
 *  @return AIDRL_OK, or AIDRL_E_INVALID_HANDLE for a handle that is not
 *  open. */
AIDRL_API int32_t aidrl_close(uint64_t handle);

/** The sizes of the session's plant. Any pointer may be NULL.
 *  @param handle an open session.
 *  @param n_state receives the length of the state vector x.
 *  @param n_output receives the length of the output vector y (and of the
 *  set point r).
 *  @param n_input receives the length of the input vector u.
 *  @return AIDRL_OK or AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_sizes(uint64_t handle, uint32_t *n_state, uint32_t *n_output, uint32_t *n_input);

/** The plant's sample period.
 *  @param handle an open session.
 *  @param seconds receives the sample period in s (must not be NULL).
 *  @return AIDRL_OK, AIDRL_E_INVALID_ARG or AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_sample_time(uint64_t handle, double *seconds);

/** The bounds the plant saturates input k to. Any pointer may be NULL.
 *  @param handle an open session.
 *  @param k which input (0 .. n_input - 1).
 *  @param input_min receives the lower bound, in the input's unit
 *  (aidrl_signal_unit() with AIDRL_SIGNAL_INPUT).
 *  @param input_max receives the upper bound.
 *  @return AIDRL_OK, AIDRL_E_INVALID_ARG for k out of range, or
 *  AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_input_bounds(uint64_t handle, uint32_t k, double *input_min, double *input_max);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Names, units and ranges of the plant's signals (C API 1.1)
 *  What the plant declares about each entry of its state, output and input
 *  vectors, so a caller labels figures and plots with the plant's own names
 *  and units (e.g. an output "T" in "degC" and an input "power" in "%" for
 *  a heater) instead of assuming them.
 *  @{ */

/** The state vector x (n_state entries). */
#define AIDRL_SIGNAL_STATE 0
/** The output vector y and the set point r (n_output entries). */
#define AIDRL_SIGNAL_OUTPUT 1
/** The input vector u (n_input entries). */
#define AIDRL_SIGNAL_INPUT 2

/** The name of entry index of a signal vector, e.g. "x2".
 *  @param handle an open session.
 *  @param signal AIDRL_SIGNAL_STATE, AIDRL_SIGNAL_OUTPUT or
 *  AIDRL_SIGNAL_INPUT.
 *  @param index which entry (0 .. the vector's length - 1).
 *  @param buf receives the NUL-terminated name, truncated to cap - 1 bytes
 *  (may be NULL when cap is 0).
 *  @param cap capacity of buf in bytes.
 *  @param needed receives the name's full length without the NUL (may be
 *  NULL).
 *  @return AIDRL_OK; AIDRL_INCOMPLETE when the name was truncated;
 *  AIDRL_E_INVALID_ARG for an unknown signal, an index out of range or a
 *  NULL buf with cap > 0; AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_signal_name(uint64_t handle, int32_t signal, uint32_t index, char *buf, uint32_t cap,
                                    uint32_t *needed);

/** The unit of entry index of a signal vector, as the plant declares it
 *  (UTF-8, e.g. "degC" or "%"; "" for a dimensionless signal).
 *  Arguments and results as aidrl_signal_name(). */
AIDRL_API int32_t aidrl_signal_unit(uint64_t handle, int32_t signal, uint32_t index, char *buf, uint32_t cap,
                                    uint32_t *needed);

/** The nominal range of entry index of a signal vector, in its unit: for
 *  states and outputs the range the plant declares (set points and initial
 *  states are drawn inside it by default), for inputs the saturation
 *  bounds (as aidrl_input_bounds()). Any pointer may be NULL.
 *  @param handle an open session.
 *  @param signal AIDRL_SIGNAL_STATE, AIDRL_SIGNAL_OUTPUT or
 *  AIDRL_SIGNAL_INPUT.
 *  @param index which entry (0 .. the vector's length - 1).
 *  @param range_min receives the lower end.
 *  @param range_max receives the upper end.
 *  @return AIDRL_OK; AIDRL_E_INVALID_ARG for an unknown signal or an index
 *  out of range; AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_signal_range(uint64_t handle, int32_t signal, uint32_t index, double *range_min,
                                     double *range_max);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Training
 *  Algorithm 1 of the paper, in slices: each aidrl_train() call does a
 *  bounded amount of work and returns, so a caller loops until AIDRL_DONE.
 *  The first call also evaluates the untrained learner (the starting
 *  point); later evaluations follow [training] eval_every. Nothing is
 *  written to disk unless aidrl_save() is called.
 *  @{ */

/** Trains for up to max_steps more environment steps (samples), rounded up
 *  to whole learner updates ([training] episodes_per_update times [task]
 *  episode_steps samples each; at least one update), and never beyond
 *  [training] total_steps.
 *  @param handle an open session with a [learner].
 *  @param max_steps bound of this call (0 means one update).
 *  @param steps_done receives the steps done by this call (may be NULL).
 *  @return AIDRL_OK when more training remains, AIDRL_DONE when total_steps
 *  is reached (then nothing more is done), AIDRL_STOPPED after a stop
 *  request, AIDRL_E_UNSUPPORTED without a learner, or another error. */
AIDRL_API int32_t aidrl_train(uint64_t handle, uint64_t max_steps, uint64_t *steps_done);

/** Asks a running or the next aidrl_train() on this handle to return
 *  AIDRL_STOPPED at its next update boundary; that call consumes the
 *  request. Callable from any thread while aidrl_train() runs (a GUI's
 *  stop button, a watchdog thread), like sqlite3_interrupt(). It takes no
 *  lock but the registry's, so it is not async-signal-safe: from a signal
 *  handler, set a flag and call it from a thread.
 *  @return AIDRL_OK or AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_request_stop(uint64_t handle);

/** Where training stands. Callable from any thread, also during
 *  aidrl_train() (it reads a snapshot taken after each update). Any pointer
 *  may be NULL.
 *  @param handle an open session.
 *  @param steps receives the environment steps trained so far.
 *  @param total_steps receives the target ([training] total_steps); 0
 *  without a learner.
 *  @param updates receives the learner updates done.
 *  @param has_evaluation receives 1 once an evaluation has been made
 *  (by training or aidrl_evaluate()), else 0.
 *  @param last_mean_return receives the mean return of the most recent
 *  evaluation (0 if none).
 *  @param last_mean_abs_error receives its mean |r - y| per step, in the
 *  output's unit (summed over the outputs when there are several; 0 if
 *  none).
 *  @return AIDRL_OK or AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_progress(uint64_t handle, uint64_t *steps, uint64_t *total_steps, uint64_t *updates,
                                 int32_t *has_evaluation, double *last_mean_return,
                                 double *last_mean_abs_error);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Evaluation
 *  @{ */

/** Runs the fixed evaluation set ([evaluation] episodes) with the
 *  deterministic policy (the learner's mean action on top of the prior).
 *  Figures are over episodes; the standard deviations are population ones.
 *  Any output pointer may be NULL. A caller-owned loop (aidrl_control_step)
 *  must be restarted with aidrl_reset() afterwards.
 *  @param handle an open session.
 *  @param mean_return receives the mean episode return (sum of rewards).
 *  @param std_return receives its standard deviation.
 *  @param mean_abs_error receives the mean of the per-episode mean |r - y|
 *  per step, in the output's unit. With several outputs |r - y| is the sum
 *  over outputs of |r_i - y_i| (aidrl_evaluation_outputs() gives each
 *  output's own figures).
 *  @param std_abs_error receives its standard deviation.
 *  @return AIDRL_OK or an error (e.g. AIDRL_E_FORMAT for a bad episodes
 *  file). */
AIDRL_API int32_t aidrl_evaluate(uint64_t handle, double *mean_return, double *std_return,
                                 double *mean_abs_error, double *std_abs_error);

/** Per-episode figures of the most recent evaluation (by aidrl_evaluate()
 *  or by training), in the order of the episodes file.
 *  @param handle an open session.
 *  @param returns receives each episode's return (capacity cap; may be NULL
 *  when cap is 0).
 *  @param mean_abs_errors receives each episode's mean |r - y| per step,
 *  summed over outputs, in the output's unit (capacity cap; may be NULL
 *  when cap is 0).
 *  @param cap capacity of both arrays, in elements.
 *  @param n_episodes receives the number of episodes (may be NULL).
 *  @return AIDRL_OK; AIDRL_INCOMPLETE when cap < the number of episodes
 *  (the first cap are written); AIDRL_E_BAD_STATE before any evaluation. */
AIDRL_API int32_t aidrl_evaluation_episodes(uint64_t handle, double *returns, double *mean_abs_errors,
                                            uint32_t cap, uint32_t *n_episodes);

/** Per-output figures of the most recent evaluation (C API 1.1): for each
 *  output i, the mean over episodes of the per-episode mean |r_i - y_i|
 *  per step and its standard deviation (population), in that output's unit
 *  (aidrl_signal_unit() with AIDRL_SIGNAL_OUTPUT). With one output they
 *  equal aidrl_evaluate()'s mean_abs_error and std_abs_error.
 *  @param handle an open session.
 *  @param mean_abs_error receives each output's mean (capacity cap; may be
 *  NULL when cap is 0).
 *  @param std_abs_error receives each output's standard deviation
 *  (capacity cap; may be NULL when cap is 0).
 *  @param cap capacity of both arrays, in elements.
 *  @param n_output receives the number of outputs (may be NULL).
 *  @return AIDRL_OK; AIDRL_INCOMPLETE when cap < the number of outputs
 *  (the first cap are written); AIDRL_E_INVALID_ARG for a NULL array with
 *  cap > 0; AIDRL_E_BAD_STATE before any evaluation. */
AIDRL_API int32_t aidrl_evaluation_outputs(uint64_t handle, double *mean_abs_error, double *std_abs_error,
                                           uint32_t cap, uint32_t *n_output);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name A control loop owned by the caller
 *  For a plant the caller simulates or drives itself (MATLAB, Simulink, a C
 *  program): once per sample, pass the measured state, output and set point
 *  and apply the returned input. The session's own plant is not stepped.
 *  @{ */

/** Starts a new caller-owned run: clears the prior's memory (integrators,
 *  filters), the integrated error and the supervisor's last input. The
 *  learner is unchanged.
 *  @return AIDRL_OK or an error. */
AIDRL_API int32_t aidrl_reset(uint64_t handle);

/** One control step: the input for state x, output y and set point r, by
 *  the same law as training and evaluation (the prior plus the scaled mean
 *  action of the learner, through the safety supervisor when enabled). The
 *  input is not saturated; the plant saturates it to its bounds.
 *  @param handle an open session.
 *  @param x the state (nx = n_state values).
 *  @param nx length of x.
 *  @param y the output (ny = n_output values).
 *  @param ny length of y.
 *  @param r the set point (nr = n_output values).
 *  @param nr length of r.
 *  @param u receives the input (nu = n_input values).
 *  @param nu length of u.
 *  @return AIDRL_OK; AIDRL_E_INVALID_ARG for a NULL array, a wrong length
 *  or a non-finite value (u is then unchanged). */
AIDRL_API int32_t aidrl_control_step(uint64_t handle, const double *x, uint32_t nx, const double *y,
                                     uint32_t ny, const double *r, uint32_t nr, double *u, uint32_t nu);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name An environment over the session's plant (C API 1.2)
 *  For a learner outside the toolkit (a Gymnasium-style environment): the
 *  session's own plant is stepped with an action the caller chooses, by the
 *  toolkit's law u = u_prior + action_scale * action (with no prior,
 *  action_offset + action_scale * action; through the safety supervisor
 *  when enabled), with the task's observation, reward and episode length.
 *  The session's learner is neither asked nor told. The episode lives in
 *  the session's closed loop, which training, evaluation and the
 *  caller-owned loop also use: aidrl_train(), aidrl_evaluate(),
 *  aidrl_reset() and aidrl_control_step() end it (the next
 *  aidrl_env_step() then gives AIDRL_E_BAD_STATE), and aidrl_env_reset()
 *  starts over whatever ran before. The environment draws from a generator
 *  of its own, so it never changes what training does next.
 *  @{ */

/** The lengths of the environment's vectors and episodes. Any pointer may
 *  be NULL.
 *  @param handle an open session.
 *  @param n_obs receives the length of the observation (the task's, as the
 *  learner sees it).
 *  @param n_action receives the length of the action (n_input).
 *  @param episode_steps receives the samples of an episode ([task]
 *  episode_steps; also the steps per episode of an evaluation).
 *  @return AIDRL_OK or AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_env_sizes(uint64_t handle, uint32_t *n_obs, uint32_t *n_action,
                                  uint32_t *episode_steps);

/** Starts an episode as training does: from a generator seeded by seed, a
 *  set point per output uniform in [task] setpoint_min..setpoint_max, an
 *  initial state per state uniform in initial_state_min..max (a simulator
 *  only), a plant seed, then the ensemble's parameters if [task] has one.
 *  The same seed gives the same episode; seed = [training] seed gives the
 *  first episode of training.
 *  @param handle an open session.
 *  @param seed the episode's seed.
 *  @param obs receives the first observation (n_obs values).
 *  @param n_obs length of obs.
 *  @return AIDRL_OK; AIDRL_E_INVALID_ARG for a NULL obs or a wrong length
 *  (nothing changed); another error from the plant. */
AIDRL_API int32_t aidrl_env_reset(uint64_t handle, uint64_t seed, double *obs, uint32_t n_obs);

/** One sample of the episode: the input for action, the plant step, the
 *  reward. The episode is truncated after [task] episode_steps samples; the
 *  task has no terminal states.
 *  @param handle an open session.
 *  @param action the action (n_action values, finite).
 *  @param n_action length of action.
 *  @param obs receives the next observation (n_obs values).
 *  @param n_obs length of obs.
 *  @param reward receives the reward of the sample (must not be NULL).
 *  @param terminated receives 0 (may be NULL).
 *  @param truncated receives 1 on the episode's last sample, else 0 (may
 *  be NULL).
 *  @return AIDRL_OK; AIDRL_E_INVALID_ARG for a NULL array, a wrong length
 *  or a non-finite action (nothing changed); AIDRL_E_BAD_STATE before
 *  aidrl_env_reset(), after the episode's last sample, or after another
 *  call used the loop (call aidrl_env_reset); another error from the
 *  plant. */
AIDRL_API int32_t aidrl_env_step(uint64_t handle, const double *action, uint32_t n_action, double *obs,
                                 uint32_t n_obs, double *reward, int32_t *terminated, int32_t *truncated);

/** The signals of the environment's current sample: after aidrl_env_reset()
 *  the start, after aidrl_env_step() the sample it ended in. Each array may
 *  be NULL to skip it; one given must have its vector's length.
 *  @param handle an open session.
 *  @param x receives the state (nx = n_state values).
 *  @param nx length of x.
 *  @param y receives the output (ny = n_output values).
 *  @param ny length of y.
 *  @param r receives the set point (nr = n_output values).
 *  @param nr length of r.
 *  @param u receives the input the plant applied in the last step, after
 *  saturation (nu = n_input values; the plant's safe input after a reset).
 *  @param nu length of u.
 *  @param step receives the samples done in the episode (may be NULL).
 *  @return AIDRL_OK; AIDRL_E_INVALID_ARG for a wrong length;
 *  AIDRL_E_BAD_STATE when no episode has been started or another call used
 *  the loop since. */
AIDRL_API int32_t aidrl_env_signals(uint64_t handle, double *x, uint32_t nx, double *y, uint32_t ny,
                                    double *r, uint32_t nr, double *u, uint32_t nu, uint32_t *step);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Checkpoints
 *  The checkpoint files of `aidrl train` (trainer state, logs, the complete
 *  learner state; checksummed, written atomically), so a session and the
 *  CLI can continue each other's runs.
 *  @{ */

/** Writes a checkpoint of the session's training state to path (UTF-8).
 *  @return AIDRL_OK; AIDRL_E_UNSUPPORTED without a learner; AIDRL_E_IO when
 *  the file cannot be written. */
AIDRL_API int32_t aidrl_save(uint64_t handle, const char *path);

/** Replaces the session's training state (learner, progress, random
 *  generator) with the checkpoint at path, so aidrl_train() continues that
 *  run and aidrl_evaluate() and aidrl_control_step() use its learner.
 *  @return AIDRL_OK; AIDRL_E_UNSUPPORTED without a learner; AIDRL_E_FORMAT
 *  for a corrupt file or one of another learner; AIDRL_E_IO when it cannot
 *  be read. The session is unchanged on error. */
AIDRL_API int32_t aidrl_load(uint64_t handle, const char *path);
/** @} */

/* ------------------------------------------------------------------------ */
/** @name Errors and log messages
 *  @{ */

/** The message of the last call on handle that set one: "" after a success.
 *  For handle 0 or a handle that is not open, the message of the calling
 *  thread's last call that had no open handle (a failed open, a stale
 *  handle). Never changes the stored message.
 *  @param handle a session, or 0.
 *  @param buf receives the NUL-terminated message, truncated to cap - 1
 *  bytes (may be NULL when cap is 0).
 *  @param cap capacity of buf in bytes.
 *  @param needed receives the message's full length without the NUL (may be
 *  NULL).
 *  @return AIDRL_OK, or AIDRL_INCOMPLETE when the message was truncated. */
AIDRL_API int32_t aidrl_errmsg(uint64_t handle, char *buf, uint32_t cap, uint32_t *needed);

/** The status the last call on handle returned (for handle 0 or a handle
 *  that is not open: the calling thread's last call without an open handle).
 *  @param handle a session, or 0.
 *  @param code receives the status (must not be NULL).
 *  @return AIDRL_OK, or AIDRL_E_INVALID_ARG when code is NULL. */
AIDRL_API int32_t aidrl_errcode(uint64_t handle, int32_t *code);

/** Takes the oldest message out of the session's log queue. Messages come
 *  from the core and the plugins as "source: text", plus one line per
 *  evaluation during training. The queue holds the latest 256 messages; when
 *  older ones were dropped, the next message says how many. Callable from
 *  any thread.
 *  @param handle an open session.
 *  @param level receives the level, AIDRL_LOG_DEBUG .. AIDRL_LOG_ERROR
 *  (may be NULL).
 *  @param buf receives the NUL-terminated message, truncated to cap - 1
 *  bytes (may be NULL when cap is 0).
 *  @param cap capacity of buf in bytes.
 *  @param needed receives the full length without the NUL (may be NULL).
 *  @return AIDRL_OK; AIDRL_INCOMPLETE when truncated (the message is removed
 *  all the same, so a fixed buffer never stalls the queue); AIDRL_EMPTY when
 *  there is no message. */
AIDRL_API int32_t aidrl_log_pop(uint64_t handle, int32_t *level, char *buf, uint32_t cap, uint32_t *needed);

/** Queues only messages at min_level and above (default AIDRL_LOG_INFO).
 *  @param handle an open session.
 *  @param min_level AIDRL_LOG_DEBUG to AIDRL_LOG_ERROR; 4 queues nothing.
 *  @return AIDRL_OK, or AIDRL_E_INVALID_ARG for a level outside 0..4. */
AIDRL_API int32_t aidrl_set_log_level(uint64_t handle, int32_t min_level);
/** @} */

/** @} */

#ifdef __cplusplus
}
#endif

#endif /* AIDRL_H */
