// aidrl.h repeats plugin.h's status codes and log levels so that it stands
// alone (MATLAB parses it without plugin.h). This file is the proof that the
// copies agree: it reads aidrl.h's values, forgets the macros, reads
// plugin.h's and compares them at compile time. Nothing here is run.
#include "export.hpp"

#include <cstdint>

namespace {
constexpr int32_t kHost[] = {AIDRL_OK,          AIDRL_INCOMPLETE,    AIDRL_E_DISCARD, AIDRL_E_INVALID_ARG,
                             AIDRL_E_BAD_STATE, AIDRL_E_UNSUPPORTED, AIDRL_E_VERSION, AIDRL_E_IO,
                             AIDRL_E_TIMEOUT,   AIDRL_E_NOMEM,       AIDRL_E_FORMAT,  AIDRL_E_INTERNAL,
                             AIDRL_E_FATAL,     AIDRL_LOG_DEBUG,     AIDRL_LOG_INFO,  AIDRL_LOG_WARNING,
                             AIDRL_LOG_ERROR};
constexpr int32_t kHostOnly[] = {AIDRL_E_INVALID_HANDLE, AIDRL_DONE, AIDRL_STOPPED, AIDRL_EMPTY};
}  // namespace

#undef AIDRL_OK
#undef AIDRL_INCOMPLETE
#undef AIDRL_E_DISCARD
#undef AIDRL_E_INVALID_ARG
#undef AIDRL_E_BAD_STATE
#undef AIDRL_E_UNSUPPORTED
#undef AIDRL_E_VERSION
#undef AIDRL_E_IO
#undef AIDRL_E_TIMEOUT
#undef AIDRL_E_NOMEM
#undef AIDRL_E_FORMAT
#undef AIDRL_E_INTERNAL
#undef AIDRL_E_FATAL
#undef AIDRL_LOG_DEBUG
#undef AIDRL_LOG_INFO
#undef AIDRL_LOG_WARNING
#undef AIDRL_LOG_ERROR

#include <aidrl/plugin.h>

#ifndef AIDRL_E_FATAL
#error "plugin.h must define the status codes aidrl.h repeats"
#endif

namespace {
constexpr int32_t kPlugin[] = {AIDRL_OK,          AIDRL_INCOMPLETE,    AIDRL_E_DISCARD, AIDRL_E_INVALID_ARG,
                               AIDRL_E_BAD_STATE, AIDRL_E_UNSUPPORTED, AIDRL_E_VERSION, AIDRL_E_IO,
                               AIDRL_E_TIMEOUT,   AIDRL_E_NOMEM,       AIDRL_E_FORMAT,  AIDRL_E_INTERNAL,
                               AIDRL_E_FATAL,     AIDRL_LOG_DEBUG,     AIDRL_LOG_INFO,  AIDRL_LOG_WARNING,
                               AIDRL_LOG_ERROR};

constexpr bool same_values() {
  for (unsigned i = 0; i < sizeof kHost / sizeof kHost[0]; ++i)
    if (kHost[i] != kPlugin[i]) return false;
  return sizeof kHost == sizeof kPlugin;
}
static_assert(same_values(), "aidrl.h and plugin.h disagree on a status code or log level value");

// The host-only codes live in their own ranges (>= 100, <= -100), away from
// every code plugin.h defines, so plugin.h can grow without a clash.
constexpr bool host_codes_apart() {
  for (int32_t host : kHostOnly) {
    if (host > -100 && host < 100) return false;
    for (int32_t plugin : kPlugin)
      if (host == plugin) return false;
  }
  return true;
}
static_assert(host_codes_apart(), "a host-only status code collides with plugin.h's range");
}  // namespace
