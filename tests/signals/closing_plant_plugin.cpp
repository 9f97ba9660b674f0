/**
 * @file closing_plant_plugin.cpp
 * Test fixture: a plant that reports through the host's log every call the
 * host makes that matters for leaving a device safe ("step N", "safe_stop",
 * "destroy"), so a test can count them. Built three times with different
 * macros:
 *   CLOSING_PLANT_NAME      the plugin's name (and file name)
 *   CLOSING_PLANT_FLAGS     AIDRL_PLANT_FLAG_REALTIME or _SIMULATOR
 *   CLOSING_PLANT_BAD_INFO  1: info() declares a sample time of 0, which the
 *                           host refuses after create() succeeded
 * It has no parameters; x follows u with a one-sample lag.
 */
#include <aidrl/plugin.h>
#include <aidrl/plugin_support.hpp>

#include <string>

namespace {

using aidrl::plugin::Error;

const char *const kStateNames[] = {"x1", "x2"};
const char *const kStateUnits[] = {"cm", "cm"};
const char *const kOutputNames[] = {"x2"};
const char *const kOutputUnits[] = {"cm"};
const char *const kInputNames[] = {"u"};
const char *const kInputUnits[] = {"V"};

}  // namespace

struct aidrl_plant {
  explicit aidrl_plant(const aidrl_host *h) : host(h) {
    shape.input_max[0] = 10.0;
    shape.state_max[0] = shape.state_max[1] = shape.output_max[0] = 10.0;
    shape.link(CLOSING_PLANT_FLAGS, CLOSING_PLANT_BAD_INFO ? 0.0 : 1.0,
               {kStateNames, kStateUnits, kOutputNames, kOutputUnits, kInputNames, kInputUnits});
  }

  void note(const std::string &what) const {
    if (host->log != nullptr) host->log(host->ctx, AIDRL_LOG_INFO, what.c_str());
  }

  const aidrl_host *host;
  double x[2] = {0.0, 0.0};
  unsigned long steps = 0;
  std::string last_error;
  aidrl::plugin::PlantInfoStore<2, 1, 1> shape;
};

namespace {

aidrl_status plant_create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  return aidrl::plugin::guarded_create(out, err, err_cap, [&] { return new aidrl_plant(host); });
}

void plant_destroy(aidrl_plant *p) {
  p->note("destroy");
  delete p;
}

const char *plant_last_error(aidrl_plant *p) { return p->last_error.c_str(); }

const aidrl_plant_info *plant_info(aidrl_plant *p) { return &p->shape.info; }

aidrl_status plant_reset(aidrl_plant *p, uint64_t, const double *x0, uint32_t nx, double *x, double *y) {
  return aidrl::plugin::guarded(p->last_error, [&] {
    if (x0 != nullptr) {
      aidrl::plugin::check_length("closing_plant: reset: x0", nx, 2);
      p->x[0] = x0[0];
      p->x[1] = x0[1];
    }
    x[0] = p->x[0];
    x[1] = p->x[1];
    y[0] = p->x[1];
    return AIDRL_OK;
  });
}

aidrl_status plant_step(aidrl_plant *p, const double *u, uint32_t nu, double *x, double *y, double *u_applied) {
  return aidrl::plugin::guarded(p->last_error, [&] {
    aidrl::plugin::check_length("closing_plant: step: u", nu, 1);
    ++p->steps;
    p->note("step " + std::to_string(p->steps));
    p->x[1] = p->x[0];
    p->x[0] = u[0];
    x[0] = p->x[0];
    x[1] = p->x[1];
    y[0] = p->x[1];
    u_applied[0] = u[0];
    return AIDRL_OK;
  });
}

aidrl_status plant_safe_stop(aidrl_plant *p) {
  p->note("safe_stop");
  return AIDRL_OK;
}

const aidrl_plant_api kApi = {
    sizeof(aidrl_plant_api), plant_create, plant_destroy, plant_last_error, plant_info, plant_reset, plant_step,
    plant_safe_stop,         nullptr,
};

const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_PLANT,
    CLOSING_PLANT_NAME,
    "0.1.0",
    "Test fixture: logs every step, safe_stop and destroy the host calls",
    0,
    nullptr,
    &kApi,
};

}  // namespace

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;
  return &kDescriptor;
}
