// The boundary: every exported function runs its body through one of these,
// so no exception leaves the library, every failure has a status and a
// message, and a session that hit an unrecoverable error refuses further
// work instead of touching instances that may only be destroyed.
#pragma once

#include "registry.hpp"

#include <mutex>
#include <stdexcept>
#include <string>

namespace aidrl::capi {

/// A failure raised by the C layer itself (argument checks).
class ApiError : public std::runtime_error {
 public:
  ApiError(int32_t status, const std::string &message) : std::runtime_error(message), status_(status) {}
  int32_t status() const noexcept { return status_; }

 private:
  int32_t status_;
};

/// The status for the exception in flight; writes its text to message.
int32_t status_of_current_exception(std::string &message) noexcept;
/// Whether a status leaves the session usable only for closing.
bool is_unrecoverable(int32_t status) noexcept;
/// Records a failure of a call without an open handle in the thread error.
int32_t record_thread_error(int32_t status, const char *fn, const std::string &message) noexcept;
/// AIDRL_E_INVALID_HANDLE with a message naming the id.
int32_t invalid_handle(const char *fn, uint64_t id) noexcept;
/// Stores a call's status and message in the handle.
void record(Handle &h, int32_t status, const std::string &message) noexcept;

/// Runs body(Handle &) -> status for the session id under its call lock,
/// and records the outcome in the handle.
template <class Body>
int32_t with_handle(const char *fn, uint64_t id, Body &&body) noexcept {
  std::shared_ptr<Handle> h;
  try {
    h = find_handle(id);
  } catch (...) {
    return record_thread_error(AIDRL_E_NOMEM, fn, "out of memory");
  }
  if (!h) return invalid_handle(fn, id);
  std::unique_lock<std::mutex> lock(h->call_mutex, std::defer_lock);
  int32_t status = AIDRL_OK;
  std::string message;
  try {
    lock.lock();
    if (!h->session)  // closed by another thread while this call waited
      throw ApiError(AIDRL_E_INVALID_HANDLE, "handle " + std::to_string(id) + " was closed during the call");
    if (!h->broken.empty())
      throw ApiError(AIDRL_E_BAD_STATE, "the session is unusable after an earlier error (" + h->broken +
                                            "); close it and open a new one");
    status = body(*h);
  } catch (...) {
    status = status_of_current_exception(message);
    try {
      message = std::string(fn) + ": " + message;
      if (is_unrecoverable(status) && lock.owns_lock()) h->broken = message;
    } catch (...) {
    }
  }
  record(*h, status, message);
  return status;
}

/// Runs body(Handle &) for an any-thread call: no call lock, nothing recorded
/// in the handle (so a poll never hides the error of a running call).
template <class Body>
int32_t with_handle_nolock(const char *fn, uint64_t id, Body &&body) noexcept {
  try {
    std::shared_ptr<Handle> h = find_handle(id);
    if (!h) return invalid_handle(fn, id);
    return body(*h);
  } catch (...) {
    std::string message;
    const int32_t status = status_of_current_exception(message);
    return record_thread_error(status, fn, message);
  }
}

/// Copies text into a caller buffer: NUL-terminated, truncated to cap - 1.
/// Returns AIDRL_INCOMPLETE when truncated.
int32_t copy_text(const std::string &text, char *buf, uint32_t cap, uint32_t *needed) noexcept;

}  // namespace aidrl::capi
