/**
 * @file params.hpp
 * Reading a plugin's resolved parameter values through the host services,
 * one line each. The host has validated every value against the plugin's
 * schema (type, range, choices, integrality) before create(), so a plugin
 * reads them without checking them again.
 */
#ifndef AIDRL_SDK_PARAMS_HPP
#define AIDRL_SDK_PARAMS_HPP

#include <aidrl/plugin.h>
#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/struct_size.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace aidrl::sdk {

/** Reads resolved parameter values through the host services. Every read
 *  throws Error on failure, so constructors stay linear. */
class Params {
 public:
  /** Reads through host (must stay valid while this object is used). */
  explicit Params(const aidrl_host *host) : host_(host) {
    if (host_ == nullptr) throw Error(AIDRL_E_INVALID_ARG, "host services are missing (host is NULL)");
    require_v1_0_size("aidrl_host", host_->struct_size, AIDRL_HOST_SIZE_V1_0);
    if (host_->param_real == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "host services are missing (param_real is NULL)");
  }
  /** A REAL parameter. */
  double real(const char *name) const {
    double v = 0.0;
    check(host_->param_real(host_->ctx, name, &v), name);
    return v;
  }
  /** An INT parameter. The host has checked it is integral; checked again
   *  here only because casting a non-finite or huge double is undefined. */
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
  /** Logs a message through the host (a no-op if the host has no log). */
  void log(int32_t level, const std::string &message) const {
    if (host_->log != nullptr) host_->log(host_->ctx, level, message.c_str());
  }

 private:
  void check(aidrl_status s, const char *name) const {
    if (s < 0) throw Error(s, std::string("parameter '") + name + "' could not be read");
  }
  const aidrl_host *host_;
};

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_PARAMS_HPP
