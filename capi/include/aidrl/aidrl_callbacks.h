/*
 * aidrl host C API: callbacks, for C and C++ callers only.
 *
 * Kept out of aidrl.h on purpose: MATLAB's loadlibrary cannot parse
 * function-pointer types, and a callback into MATLAB would run on a thread
 * MATLAB does not own. C programs that prefer being told over polling
 * (aidrl_progress, aidrl_log_pop) register these instead.
 *
 * A callback runs on the thread inside aidrl_train() (or whichever call
 * logs), while the library holds the handle's call lock. From inside it,
 * call only aidrl_request_stop(), aidrl_progress() and aidrl_log_pop();
 * any other call on the same handle would wait for itself.
 */
#ifndef AIDRL_CALLBACKS_H
#define AIDRL_CALLBACKS_H

#include <aidrl/aidrl.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @addtogroup capi
 *  @{ */

/** Called after each learner update and after each evaluation.
 *  @param user the pointer given at registration.
 *  @param steps environment steps trained so far.
 *  @param total_steps the target ([training] total_steps).
 *  @param has_evaluation 1 once an evaluation has been made.
 *  @param last_mean_return mean return of the most recent evaluation.
 *  @param last_mean_abs_error its mean |r - y| per step, in the output's
 *  unit (summed over the outputs when there are several). */
typedef void (*aidrl_progress_fn)(void *user, uint64_t steps, uint64_t total_steps, int32_t has_evaluation,
                                  double last_mean_return, double last_mean_abs_error);

/** Called for each log message at or above the level set with
 *  aidrl_set_log_level(), instead of queueing it for aidrl_log_pop().
 *  @param user the pointer given at registration.
 *  @param level AIDRL_LOG_DEBUG .. AIDRL_LOG_ERROR.
 *  @param message "source: text", valid during the call only. */
typedef void (*aidrl_log_fn)(void *user, int32_t level, const char *message);

/** Registers (fn non-NULL) or removes (fn NULL) the progress callback.
 *  @return AIDRL_OK or AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_set_progress_callback(uint64_t handle, aidrl_progress_fn fn, void *user);

/** Registers (fn non-NULL) or removes (fn NULL) the log callback; while one
 *  is registered, messages bypass the queue.
 *  @return AIDRL_OK or AIDRL_E_INVALID_HANDLE. */
AIDRL_API int32_t aidrl_set_log_callback(uint64_t handle, aidrl_log_fn fn, void *user);

/** @} */

#ifdef __cplusplus
}
#endif

#endif /* AIDRL_CALLBACKS_H */
