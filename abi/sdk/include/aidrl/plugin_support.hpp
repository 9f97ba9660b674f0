/**
 * @file plugin_support.hpp
 * Header-only C++17 helpers for writing an aidrl plugin against plugin.h.
 *
 * Not part of the ABI: nothing here crosses the boundary. It exists so that
 * every C++ plugin turns exceptions into status codes and error text the same
 * way, and reads its parameters with one line each.
 */
#ifndef AIDRL_PLUGIN_SUPPORT_HPP
#define AIDRL_PLUGIN_SUPPORT_HPP

#include <aidrl/plugin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace aidrl::plugin {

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

/** Runs body, mapping exceptions to status codes and storing their text in
 *  last_error; clears last_error on success. Use in every exported function
 *  that has an instance. */
template <class Body>
aidrl_status guarded(std::string &last_error, Body &&body) noexcept {
  try {
    last_error.clear();
    return body();
  } catch (const Error &e) {
    try { last_error = e.what(); } catch (...) {}
    return e.code();
  } catch (const std::bad_alloc &) {
    try { last_error = "out of memory"; } catch (...) {}
    return AIDRL_E_NOMEM;
  } catch (const std::exception &e) {
    try { last_error = e.what(); } catch (...) {}
    return AIDRL_E_INTERNAL;
  } catch (...) {
    try { last_error = "unknown exception"; } catch (...) {}
    return AIDRL_E_INTERNAL;
  }
}

/** Runs a create() body that returns a new object; on failure writes the
 *  message into the caller's buffer and leaves *out NULL. */
template <class T, class Make>
aidrl_status guarded_create(T **out, char *err, uint32_t err_cap, Make &&make) noexcept {
  if (out == nullptr) {
    copy_error(err, err_cap, "create: out is NULL");
    return AIDRL_E_INVALID_ARG;
  }
  *out = nullptr;
  try {
    *out = make();
    return AIDRL_OK;
  } catch (const Error &e) {
    copy_error(err, err_cap, e.what());
    return e.code();
  } catch (const std::bad_alloc &) {
    copy_error(err, err_cap, "out of memory");
    return AIDRL_E_NOMEM;
  } catch (const std::exception &e) {
    copy_error(err, err_cap, e.what());
    return AIDRL_E_INTERNAL;
  } catch (...) {
    copy_error(err, err_cap, "unknown exception");
    return AIDRL_E_INTERNAL;
  }
}

/** Throws AIDRL_E_INVALID_ARG unless got == want (a vector length check). */
inline void check_length(const char *what, uint32_t got, uint32_t want) {
  if (got != want)
    throw Error(AIDRL_E_INVALID_ARG, std::string(what) + ": length " + std::to_string(got) +
                                         ", expected " + std::to_string(want));
}

/** @name Reading and filling structs the host owns
 *  The host fills aidrl_host, aidrl_learner_config, aidrl_tuning_plant and
 *  aidrl_learner_stats with the struct_size it was compiled with, which may
 *  be older (smaller) or newer (larger) than this plugin's sizeof. These
 *  helpers apply plugin.h's rules so a plugin built against a later minor
 *  still runs in a 1.0 host.
 *  @{ */

/** Throws AIDRL_E_INVALID_ARG unless struct_size covers every member of ABI
 *  1.0 (size_v1_0, an AIDRL_<STRUCT>_SIZE_V1_0 constant). Compare with the
 *  1.0 size, never with sizeof: a larger sizeof (a later minor) would
 *  refuse every older host. where names the call and struct in the message,
 *  e.g. "create: aidrl_learner_config". */
inline void require_v1_0_size(const char *where, uint32_t struct_size, std::size_t size_v1_0) {
  if (struct_size < size_v1_0)
    throw Error(AIDRL_E_INVALID_ARG, std::string(where) + " has struct_size " + std::to_string(struct_size) +
                                         ", below the " + std::to_string(size_v1_0) +
                                         " bytes of ABI 1.0 (a host sets it to its own sizeof)");
}

/** True when the struct s (not NULL), of the struct_size its writer
 *  declared, holds member (a pointer to member of the same struct): the C++
 *  spelling of AIDRL_STRUCT_HAS(). Only the member's address is formed,
 *  nothing is read. */
template <class Struct, class Member>
bool has_member(const Struct *s, Member Struct::*member) noexcept {
  const auto *base = reinterpret_cast<const unsigned char *>(s);
  const auto *at = reinterpret_cast<const unsigned char *>(&(s->*member));
  return static_cast<std::size_t>(at - base) + sizeof(Member) <= s->struct_size;
}

/** The value of member in s if its writer's struct_size covers it, else
 *  absent (the default a member added after 1.0 documents). */
template <class Struct, class Member>
Member member_or(const Struct *s, Member Struct::*member, Member absent) noexcept {
  return has_member(s, member) ? s->*member : absent;
}

/** Fills the host's aidrl_learner_stats (may be NULL): count, names and
 *  values, each only if the host's struct_size covers it. struct_size is the
 *  host's and is never written. */
inline void fill_learner_stats(aidrl_learner_stats *stats, uint32_t count, const char *const *names,
                               const double *values) noexcept {
  if (stats == nullptr) return;
  if (has_member(stats, &aidrl_learner_stats::count)) stats->count = count;
  if (has_member(stats, &aidrl_learner_stats::names)) stats->names = names;
  if (has_member(stats, &aidrl_learner_stats::values)) stats->values = values;
}
/** @} */

/** Names and units of a plant's states, outputs and inputs, as static
 *  arrays (string literals), for PlantInfoStore::link(). */
template <std::size_t NX, std::size_t NY, std::size_t NU>
struct PlantNames {
  const char *const (&state_names)[NX];   ///< e.g. {"x1", "x2"}
  const char *const (&state_units)[NX];   ///< e.g. {"cm", "cm"}
  const char *const (&output_names)[NY];  ///< e.g. {"x2"}
  const char *const (&output_units)[NY];  ///< e.g. {"cm"}
  const char *const (&input_names)[NU];   ///< e.g. {"u"}
  const char *const (&input_units)[NU];   ///< e.g. {"V"}
};

/** The aidrl_plant_info of a plant with NX states, NY outputs and NU inputs
 *  together with the arrays it points to, so a plant sets numbers and calls
 *  link() once instead of wiring every pointer. Lives inside the plant
 *  instance (it is not copyable: the info points into it). */
template <std::size_t NX, std::size_t NY, std::size_t NU>
struct PlantInfoStore {
  double input_min[NU]{};   ///< lower input bounds
  double input_max[NU]{};   ///< upper input bounds
  double input_safe[NU]{};  ///< the safe input
  double state_min[NX]{};   ///< nominal state range, low
  double state_max[NX]{};   ///< nominal state range, high
  double output_min[NY]{};  ///< nominal output range, low
  double output_max[NY]{};  ///< nominal output range, high
  aidrl_plant_info info{};  ///< what the plugin's info() returns

  PlantInfoStore() = default;
  PlantInfoStore(const PlantInfoStore &) = delete;
  PlantInfoStore &operator=(const PlantInfoStore &) = delete;

  /** Fills info: sizes, flags (AIDRL_PLANT_FLAG_*), sample time, and
   *  pointers to the arrays above and to names (static storage). */
  void link(uint32_t flags, double sample_time_s, const PlantNames<NX, NY, NU> &names) {
    info.struct_size = sizeof(aidrl_plant_info);
    info.flags = flags;
    info.n_state = static_cast<uint32_t>(NX);
    info.n_output = static_cast<uint32_t>(NY);
    info.n_input = static_cast<uint32_t>(NU);
    info.sample_time_s = sample_time_s;
    info.input_min = input_min;
    info.input_max = input_max;
    info.input_safe = input_safe;
    info.state_min = state_min;
    info.state_max = state_max;
    info.output_min = output_min;
    info.output_max = output_max;
    info.state_names = names.state_names;
    info.state_units = names.state_units;
    info.output_names = names.output_names;
    info.output_units = names.output_units;
    info.input_names = names.input_names;
    info.input_units = names.input_units;
  }
};

/** Reads resolved parameter values through the host services. Every read
 *  throws Error on failure, so create() bodies stay linear. */
class Params {
 public:
  /** Reads through host (must stay valid while this object is used). */
  explicit Params(const aidrl_host *host) : host_(host) {
    if (host_ == nullptr) throw Error(AIDRL_E_INVALID_ARG, "create: host services are missing");
    require_v1_0_size("create: aidrl_host", host_->struct_size, AIDRL_HOST_SIZE_V1_0);
    if (host_->param_real == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "create: host services are missing");
  }
  /** A REAL parameter. */
  double real(const char *name) const {
    double v = 0.0;
    check(host_->param_real(host_->ctx, name, &v), name);
    return v;
  }
  /** An INT parameter (the host has checked it is integral; checked again
   *  here because the cast of a non-finite or huge double is undefined). */
  int64_t integer(const char *name) const {
    const double v = real(name);
    if (!(v >= -9.2e18 && v <= 9.2e18) || v != static_cast<double>(static_cast<int64_t>(v)))
      throw Error(AIDRL_E_INVALID_ARG, std::string("parameter '") + name + "' must be an integer");
    return static_cast<int64_t>(v);
  }
  /** A BOOL parameter. */
  bool boolean(const char *name) const { return real(name) != 0.0; }
  /** A STRING parameter. */
  std::string text(const char *name) const {
    uint32_t needed = 0;
    char small[256];
    const aidrl_status s = host_->param_text(host_->ctx, name, small, sizeof small, &needed);
    if (s == AIDRL_OK) return std::string(small, needed);
    if (s != AIDRL_INCOMPLETE) check(s, name);
    std::string big(needed + 1, '\0');
    check(host_->param_text(host_->ctx, name, &big[0], needed + 1, &needed), name);
    big.resize(needed);
    return big;
  }
  /** A REAL_LIST or INT_LIST parameter. */
  std::vector<double> list(const char *name) const {
    uint32_t count = 0;
    std::vector<double> v(16);
    aidrl_status s = host_->param_list(host_->ctx, name, v.data(), static_cast<uint32_t>(v.size()), &count);
    if (s == AIDRL_INCOMPLETE) {
      v.resize(count);
      s = host_->param_list(host_->ctx, name, v.data(), count, &count);
    }
    check(s, name);
    v.resize(count);
    return v;
  }
  /** Logs a message through the host. */
  void log(int32_t level, const std::string &message) const {
    if (host_->log != nullptr) host_->log(host_->ctx, level, message.c_str());
  }

 private:
  void check(aidrl_status s, const char *name) const {
    if (s < 0) throw Error(s, std::string("parameter '") + name + "' could not be read");
  }
  const aidrl_host *host_;
};

}  // namespace aidrl::plugin

#endif  // AIDRL_PLUGIN_SUPPORT_HPP
