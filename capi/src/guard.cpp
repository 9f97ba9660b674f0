#include "guard.hpp"

#include <aidrl/core/errors.hpp>

#include <cstdint>
#include <cstring>
#include <new>

namespace aidrl::capi {

int32_t status_of_current_exception(std::string &message) noexcept {
  try {
    try {
      throw;
    } catch (const ApiError &e) {
      message = e.what();
      return e.status();
    } catch (const PluginCallError &e) {
      message = e.what();
      // A plugin that broke the ABI with a positive or zero "error" still failed.
      return e.status() < 0 ? e.status() : AIDRL_E_INTERNAL;
    } catch (const ManifestError &e) {
      message = e.what();
      return AIDRL_E_INVALID_ARG;
    } catch (const PluginError &e) {
      message = e.what();  // not found, not a plugin, wrong ABI: the file is the problem
      return AIDRL_E_IO;
    } catch (const DataError &e) {
      message = e.what();
      return AIDRL_E_FORMAT;
    } catch (const IoError &e) {
      message = e.what();
      return AIDRL_E_IO;
    } catch (const Error &e) {
      message = e.what();
      return AIDRL_E_BAD_STATE;
    } catch (const std::bad_alloc &) {
      message = "out of memory";
      return AIDRL_E_NOMEM;
    } catch (const std::exception &e) {
      message = std::string("internal error: ") + e.what();
      return AIDRL_E_INTERNAL;
    } catch (...) {
      message = "internal error: unknown exception";
      return AIDRL_E_INTERNAL;
    }
  } catch (...) {
    // Building the message itself failed (out of memory).
    return AIDRL_E_NOMEM;
  }
}

bool is_unrecoverable(int32_t status) noexcept {
  return status == AIDRL_E_NOMEM || status == AIDRL_E_INTERNAL || status == AIDRL_E_FATAL;
}

int32_t record_thread_error(int32_t status, const char *fn, const std::string &message) noexcept {
  ThreadError &e = thread_error();
  e.status = status;
  try {
    e.message = status == AIDRL_OK ? std::string() : std::string(fn) + ": " + message;
  } catch (...) {
    e.message.clear();
  }
  return status;
}

int32_t invalid_handle(const char *fn, uint64_t id) noexcept {
  std::string message;
  try {
    message = id == 0 ? std::string("handle 0 is not a session (did the open call fail?)")
                      : "handle " + std::to_string(id) + " is not open (closed, or never opened)";
  } catch (...) {
  }
  return record_thread_error(AIDRL_E_INVALID_HANDLE, fn, message);
}

void record(Handle &h, int32_t status, const std::string &message) noexcept {
  try {
    std::lock_guard<std::mutex> lock(h.error_mutex);
    h.last_status = status;
    h.last_message = status < 0 || status == AIDRL_INCOMPLETE ? message : std::string();
  } catch (...) {
  }
}

int32_t copy_text(const std::string &text, char *buf, uint32_t cap, uint32_t *needed) noexcept {
  const std::size_t n = text.size();
  if (needed != nullptr) *needed = n > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(n);
  if (buf != nullptr && cap > 0) {
    const std::size_t k = n < cap ? n : cap - 1;
    std::memcpy(buf, text.data(), k);
    buf[k] = '\0';
  }
  // Incomplete only when characters were lost (an empty text fits anywhere).
  return n > 0 && n >= cap ? AIDRL_INCOMPLETE : AIDRL_OK;
}

}  // namespace aidrl::capi
