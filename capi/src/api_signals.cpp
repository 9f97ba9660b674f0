// The names, units and ranges the plant declares for its state, output and
// input vectors (C API 1.1), so callers label figures with the plant's own.
#include "guard.hpp"

#include <string>
#include <vector>

namespace aidrl::capi {

namespace {

/// What the plant declares about one signal vector.
struct SignalVector {
  const char *what;  ///< for messages: "state", "output", "input"
  const std::vector<std::string> &names;
  const std::vector<std::string> &units;
  const std::vector<double> &range_min;
  const std::vector<double> &range_max;
};

SignalVector signal_vector(const aidrl::PlantInfo &info, int32_t signal) {
  switch (signal) {
    case AIDRL_SIGNAL_STATE:
      return {"state", info.state_names, info.state_units, info.state_min, info.state_max};
    case AIDRL_SIGNAL_OUTPUT:
      return {"output", info.output_names, info.output_units, info.output_min, info.output_max};
    case AIDRL_SIGNAL_INPUT:
      return {"input", info.input_names, info.input_units, info.input_min, info.input_max};
    default:
      throw ApiError(AIDRL_E_INVALID_ARG, "signal " + std::to_string(signal) +
                                              " is not AIDRL_SIGNAL_STATE (0), AIDRL_SIGNAL_OUTPUT (1) "
                                              "or AIDRL_SIGNAL_INPUT (2)");
  }
}

/// The vector of signal, after checking that index is one of its entries.
SignalVector checked_entry(Handle &h, int32_t signal, uint32_t index) {
  const SignalVector v = signal_vector(h.session->plant().info(), signal);
  if (index >= v.names.size())
    throw ApiError(AIDRL_E_INVALID_ARG, std::string(v.what) + " index " + std::to_string(index) +
                                            " out of range: the plant has " + std::to_string(v.names.size()) +
                                            " " + v.what + "(s)");
  return v;
}

void check_text_buffer(const char *buf, uint32_t cap) {
  if (buf == nullptr && cap > 0) throw ApiError(AIDRL_E_INVALID_ARG, "buf is NULL but cap > 0");
}

}  // namespace

}  // namespace aidrl::capi

using namespace aidrl::capi;

extern "C" {

int32_t aidrl_signal_name(uint64_t handle, int32_t signal, uint32_t index, char *buf, uint32_t cap,
                          uint32_t *needed) {
  return with_handle("aidrl_signal_name", handle, [&](Handle &h) {
    const SignalVector v = checked_entry(h, signal, index);
    check_text_buffer(buf, cap);
    return copy_text(v.names[index], buf, cap, needed);
  });
}

int32_t aidrl_signal_unit(uint64_t handle, int32_t signal, uint32_t index, char *buf, uint32_t cap,
                          uint32_t *needed) {
  return with_handle("aidrl_signal_unit", handle, [&](Handle &h) {
    const SignalVector v = checked_entry(h, signal, index);
    check_text_buffer(buf, cap);
    return copy_text(v.units[index], buf, cap, needed);
  });
}

int32_t aidrl_signal_range(uint64_t handle, int32_t signal, uint32_t index, double *range_min,
                           double *range_max) {
  return with_handle("aidrl_signal_range", handle, [&](Handle &h) {
    const SignalVector v = checked_entry(h, signal, index);
    if (range_min != nullptr) *range_min = v.range_min[index];
    if (range_max != nullptr) *range_max = v.range_max[index];
    return AIDRL_OK;
  });
}

}  // extern "C"
