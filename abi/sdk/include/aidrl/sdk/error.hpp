/**
 * @file error.hpp
 * Errors at the plugin boundary: the exception a plugin throws (Error, with
 * the status it maps to), the guards that turn any exception into a status
 * and a message, and the argument checks the function-table wrapper makes.
 *
 * Messages say what is wrong and how to fix it, without naming the plugin or
 * the call: the host prefixes every plugin message once with where it came
 * from ("plant 'double_tank': reset failed with ...: <message>").
 */
#ifndef AIDRL_SDK_ERROR_HPP
#define AIDRL_SDK_ERROR_HPP

#include <aidrl/plugin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace aidrl::sdk {

/** An error with the status code it maps to at the boundary. */
class Error : public std::runtime_error {
 public:
  /** An error with status code and message. */
  Error(aidrl_status code, const std::string &message) : std::runtime_error(message), code_(code) {}
  /** The status code the boundary returns. */
  aidrl_status code() const noexcept { return code_; }

 private:
  aidrl_status code_;
};

/** Copies message into a caller buffer of capacity cap (NUL-terminated,
 *  truncated if needed). Tolerates err == NULL or cap == 0. */
inline void copy_error(char *err, uint32_t cap, const std::string &message) noexcept {
  if (err == nullptr || cap == 0) return;
  const std::size_t n = message.size() < cap - 1 ? message.size() : cap - 1;
  std::memcpy(err, message.data(), n);
  err[n] = '\0';
}

/** @cond */
namespace detail {

/** Runs body and returns its status; an exception becomes its status, and
 *  its text is handed to keep (which must not throw). */
template <class Body, class Keep>
aidrl_status run_mapped(Body &&body, Keep &&keep) noexcept {
  try {
    return body();
  } catch (const Error &e) {
    keep(e.what());
    return e.code();
  } catch (const std::bad_alloc &) {
    keep("out of memory");
    return AIDRL_E_NOMEM;
  } catch (const std::exception &e) {
    keep(e.what());
    return AIDRL_E_INTERNAL;
  } catch (...) {
    keep("unknown exception");
    return AIDRL_E_INTERNAL;
  }
}

}  // namespace detail
/** @endcond */

/** Runs body (returning an aidrl_status), mapping exceptions to status codes
 *  (Error: its code; std::bad_alloc: AIDRL_E_NOMEM; any other:
 *  AIDRL_E_INTERNAL) and storing their text in last_error; clears
 *  last_error first, so a successful call leaves it empty. */
template <class Body>
aidrl_status guarded(std::string &last_error, Body &&body) noexcept {
  last_error.clear();
  return detail::run_mapped(body, [&](const char *text) noexcept {
    try {
      last_error = text;
    } catch (...) {  // out of memory for the message: the status still tells
    }
  });
}

/** Runs a create() body that returns a new object; on failure writes the
 *  message into the caller's buffer (err, err_cap) and leaves *out NULL. */
template <class T, class Make>
aidrl_status guarded_create(T **out, char *err, uint32_t err_cap, Make &&make) noexcept {
  if (out == nullptr) {
    copy_error(err, err_cap, "out is NULL");
    return AIDRL_E_INVALID_ARG;
  }
  *out = nullptr;
  return detail::run_mapped(
      [&] {
        *out = make();
        return AIDRL_OK;
      },
      [&](const char *text) noexcept { copy_error(err, err_cap, text); });
}

/** Throws AIDRL_E_INVALID_ARG "<what>: length <got>, expected <want>"
 *  unless got == want (a vector length check). */
inline void check_length(const char *what, uint32_t got, uint32_t want) {
  if (got != want)
    throw Error(AIDRL_E_INVALID_ARG,
                std::string(what) + ": length " + std::to_string(got) + ", expected " + std::to_string(want));
}

/** Throws AIDRL_E_INVALID_ARG "<what> is NULL" if p is NULL. */
inline void check_not_null(const char *what, const void *p) {
  if (p == nullptr) throw Error(AIDRL_E_INVALID_ARG, std::string(what) + " is NULL");
}

/** The check of an array argument with its length: p must not be NULL
 *  unless the array is empty, and got must equal want. */
inline void check_array(const char *what, const void *p, uint32_t got, uint32_t want) {
  if (want != 0) check_not_null(what, p);
  check_length(what, got, want);
}

/** The check of an output array whose length the call implies (want): it
 *  must not be NULL unless empty. */
inline void check_output(const char *what, const void *p, uint32_t want) {
  if (want != 0) check_not_null(what, p);
}

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_ERROR_HPP
