// Errors, log messages, versions and status text.
#include "guard.hpp"

#include <aidrl/plugin.h>

#ifndef AIDRL_PACKAGE_VERSION_MAJOR
#error "the build defines AIDRL_PACKAGE_VERSION_MAJOR/MINOR/PATCH from the project version"
#endif

using namespace aidrl::capi;

extern "C" {

int32_t aidrl_errmsg(uint64_t handle, char *buf, uint32_t cap, uint32_t *needed) {
  try {
    std::shared_ptr<Handle> h = find_handle(handle);
    if (!h) return copy_text(thread_error().message, buf, cap, needed);
    std::lock_guard<std::mutex> lock(h->error_mutex);
    return copy_text(h->last_message, buf, cap, needed);
  } catch (...) {
    return copy_text(std::string(), buf, cap, needed);  // cannot throw for an empty text
  }
}

int32_t aidrl_errcode(uint64_t handle, int32_t *code) {
  if (code == nullptr) return AIDRL_E_INVALID_ARG;
  try {
    std::shared_ptr<Handle> h = find_handle(handle);
    if (!h) {
      *code = thread_error().status;
      return AIDRL_OK;
    }
    std::lock_guard<std::mutex> lock(h->error_mutex);
    *code = h->last_status;
    return AIDRL_OK;
  } catch (...) {
    *code = AIDRL_E_INTERNAL;
    return AIDRL_OK;
  }
}

int32_t aidrl_log_pop(uint64_t handle, int32_t *level, char *buf, uint32_t cap, uint32_t *needed) {
  return with_handle_nolock("aidrl_log_pop", handle, [&](Handle &h) {
    int32_t lv = AIDRL_LOG_INFO;
    std::string text;
    if (!h.logger.pop(lv, text)) {
      if (needed != nullptr) *needed = 0;
      if (buf != nullptr && cap > 0) buf[0] = '\0';
      return AIDRL_EMPTY;
    }
    if (level != nullptr) *level = lv;
    return copy_text(text, buf, cap, needed);
  });
}

int32_t aidrl_set_log_level(uint64_t handle, int32_t min_level) {
  return with_handle("aidrl_set_log_level", handle, [&](Handle &h) {
    if (min_level < AIDRL_LOG_DEBUG || min_level > AIDRL_LOG_ERROR + 1)
      throw ApiError(AIDRL_E_INVALID_ARG, "min_level " + std::to_string(min_level) + " is outside 0..4");
    h.logger.set_min_level(min_level);
    return AIDRL_OK;
  });
}

int32_t aidrl_version(uint32_t *major, uint32_t *minor, uint32_t *patch) {
  if (major != nullptr) *major = AIDRL_PACKAGE_VERSION_MAJOR;
  if (minor != nullptr) *minor = AIDRL_PACKAGE_VERSION_MINOR;
  if (patch != nullptr) *patch = AIDRL_PACKAGE_VERSION_PATCH;
  return AIDRL_OK;
}

int32_t aidrl_api_version(uint32_t *c_api_major, uint32_t *c_api_minor, uint32_t *plugin_abi_major,
                          uint32_t *plugin_abi_minor) {
  if (c_api_major != nullptr) *c_api_major = AIDRL_C_API_MAJOR;
  if (c_api_minor != nullptr) *c_api_minor = AIDRL_C_API_MINOR;
  if (plugin_abi_major != nullptr) *plugin_abi_major = AIDRL_ABI_MAJOR;
  if (plugin_abi_minor != nullptr) *plugin_abi_minor = AIDRL_ABI_MINOR;
  return AIDRL_OK;
}

const char *aidrl_status_text(int32_t code) {
  switch (code) {
    case AIDRL_OK: return "AIDRL_OK (success)";
    case AIDRL_INCOMPLETE: return "AIDRL_INCOMPLETE (success, output truncated to the capacity given)";
    case AIDRL_E_DISCARD: return "AIDRL_E_DISCARD (rejected, nothing changed)";
    case AIDRL_E_INVALID_ARG: return "AIDRL_E_INVALID_ARG (invalid argument)";
    case AIDRL_E_BAD_STATE: return "AIDRL_E_BAD_STATE (not allowed in the current state)";
    case AIDRL_E_UNSUPPORTED: return "AIDRL_E_UNSUPPORTED (not supported)";
    case AIDRL_E_VERSION: return "AIDRL_E_VERSION (version mismatch)";
    case AIDRL_E_IO: return "AIDRL_E_IO (input/output failed)";
    case AIDRL_E_TIMEOUT: return "AIDRL_E_TIMEOUT (timed out)";
    case AIDRL_E_NOMEM: return "AIDRL_E_NOMEM (out of memory)";
    case AIDRL_E_FORMAT: return "AIDRL_E_FORMAT (malformed data)";
    case AIDRL_E_INTERNAL: return "AIDRL_E_INTERNAL (internal error)";
    case AIDRL_E_FATAL: return "AIDRL_E_FATAL (unrecoverable)";
    case AIDRL_E_INVALID_HANDLE: return "AIDRL_E_INVALID_HANDLE (invalid handle)";
    case AIDRL_DONE: return "AIDRL_DONE (training reached total_steps)";
    case AIDRL_STOPPED: return "AIDRL_STOPPED (stopped on request)";
    case AIDRL_EMPTY: return "AIDRL_EMPTY (no message)";
    default: return code < 0 ? "unknown status (an error)" : "unknown status (success)";
  }
}

}  // extern "C"
