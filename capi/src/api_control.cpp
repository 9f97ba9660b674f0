// A control loop owned by the caller: aidrl_reset and aidrl_control_step.
#include "guard.hpp"

#include <cmath>
#include <vector>

namespace aidrl::capi {

namespace {

void check_vector(const char *name, const double *v, uint32_t got, uint32_t want, const char *size_name) {
  if (v == nullptr) throw ApiError(AIDRL_E_INVALID_ARG, std::string(name) + " is NULL");
  if (got != want)
    throw ApiError(AIDRL_E_INVALID_ARG, std::string(name) + " has length " + std::to_string(got) +
                                            ", the plant's " + size_name + " is " + std::to_string(want));
}

void check_finite(const char *name, const double *v, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw ApiError(AIDRL_E_INVALID_ARG, std::string(name) + "[" + std::to_string(i) + "] is not finite");
}

}  // namespace

}  // namespace aidrl::capi

using namespace aidrl::capi;

extern "C" {

int32_t aidrl_reset(uint64_t handle) {
  return with_handle("aidrl_reset", handle, [](Handle &h) {
    h.env_step = -1;  // the loop now holds the caller's signals
    h.session->loop().reset_control();
    return AIDRL_OK;
  });
}

int32_t aidrl_control_step(uint64_t handle, const double *x, uint32_t nx, const double *y, uint32_t ny,
                           const double *r, uint32_t nr, double *u, uint32_t nu) {
  return with_handle("aidrl_control_step", handle, [&](Handle &h) {
    const aidrl::PlantInfo &info = h.session->plant().info();
    check_vector("x", x, nx, info.n_state, "n_state");
    check_vector("y", y, ny, info.n_output, "n_output");
    check_vector("r", r, nr, info.n_output, "n_output");
    if (u == nullptr) throw ApiError(AIDRL_E_INVALID_ARG, "u is NULL");
    if (nu != info.n_input)
      throw ApiError(AIDRL_E_INVALID_ARG, "u has length " + std::to_string(nu) + ", the plant's n_input is " +
                                              std::to_string(info.n_input));
    check_finite("x", x, nx);
    check_finite("y", y, ny);
    check_finite("r", r, nr);
    // Into a local first, so u is unchanged when the controller fails.
    std::vector<double> out(nu);
    h.env_step = -1;  // the loop now holds the caller's signals
    h.session->loop().control_at(x, y, r, out.data());
    for (uint32_t k = 0; k < nu; ++k) u[k] = out[k];
    return AIDRL_OK;
  });
}

}  // extern "C"
