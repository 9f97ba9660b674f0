// The C-only callbacks of aidrl_callbacks.h.
#include "guard.hpp"

using namespace aidrl::capi;

extern "C" {

int32_t aidrl_set_progress_callback(uint64_t handle, aidrl_progress_fn fn, void *user) {
  return with_handle_nolock("aidrl_set_progress_callback", handle, [&](Handle &h) {
    std::lock_guard<std::mutex> lock(h.progress_mutex);
    h.progress_fn = fn;
    h.progress_user = fn != nullptr ? user : nullptr;
    return AIDRL_OK;
  });
}

int32_t aidrl_set_log_callback(uint64_t handle, aidrl_log_fn fn, void *user) {
  return with_handle_nolock("aidrl_set_log_callback", handle, [&](Handle &h) {
    h.logger.set_callback(fn, fn != nullptr ? user : nullptr);
    return AIDRL_OK;
  });
}

}  // extern "C"
