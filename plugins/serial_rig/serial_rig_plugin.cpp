/**
 * @file serial_rig_plugin.cpp
 * ABI glue of the serial_rig plant: descriptor and the aidrl_plant_api
 * functions over RigPlant. The driver lives in rig_plant.cpp and below;
 * this file only checks what crosses the boundary and converts it.
 */
#include "rig_config.hpp"
#include "rig_plant.hpp"

#include <aidrl/plugin.h>
#include <aidrl/plugin_support.hpp>

#include <memory>
#include <string>

using aidrl::plugin::Error;
using aidrl::serial_rig::HostHooks;
using aidrl::serial_rig::RigConfig;
using aidrl::serial_rig::RigPlant;

namespace {

const char *const kStateNames[] = {"x1", "x2"};
const char *const kStateUnits[] = {"cm", "cm"};
const char *const kOutputNames[] = {"x2"};
const char *const kOutputUnits[] = {"cm"};
const char *const kInputNames[] = {"u"};
const char *const kInputUnits[] = {"V"};

void require_pointer(const void *p, const char *what) {
  if (p == nullptr) throw Error(AIDRL_E_INVALID_ARG, std::string("serial_rig: ") + what + " is NULL");
}

}  // namespace

/** One rig connection with the info the host reads. */
struct aidrl_plant {
  aidrl_plant(const aidrl_host *host, const RigConfig &config)
      : rig(std::make_unique<RigPlant>(config, HostHooks(host))) {
    const auto &p = config.plant;
    shape.input_min[0] = p.u_min;
    shape.input_max[0] = p.u_max;
    shape.input_safe[0] = p.safe_input;
    shape.state_max[0] = shape.state_max[1] = p.level_max_nominal;
    shape.output_max[0] = p.level_max_nominal;
    shape.link(AIDRL_PLANT_FLAG_REALTIME, p.sample_time_s, {kStateNames, kStateUnits, kOutputNames, kOutputUnits, kInputNames, kInputUnits});
  }

  /** The driver; its destructor leaves the pump at the safe input. */
  std::unique_ptr<RigPlant> rig;
  /** Text of the last failed call. */
  std::string last_error;
  /** What info() returns. */
  aidrl::plugin::PlantInfoStore<2, 1, 1> shape;
};

namespace {

aidrl_status plant_create(const aidrl_host *host, aidrl_plant **out, char *err, uint32_t err_cap) {
  return aidrl::plugin::guarded_create(out, err, err_cap, [&] {
    const RigConfig config = aidrl::serial_rig::read_config(host);
    return new aidrl_plant(host, config);
  });
}

void plant_destroy(aidrl_plant *plant) {
  // ~RigPlant sends STOP and logs the counters; it never throws.
  delete plant;
}

const char *plant_last_error(aidrl_plant *plant) { return plant->last_error.c_str(); }

const aidrl_plant_info *plant_info(aidrl_plant *plant) { return &plant->shape.info; }

aidrl_status plant_reset(aidrl_plant *plant, uint64_t seed, const double *x0, uint32_t nx, double *x,
                         double *y) {
  (void)seed;  // nothing random: the rig is measured, not drawn
  (void)nx;
  return aidrl::plugin::guarded(plant->last_error, [&] {
    if (x0 != nullptr)
      throw Error(AIDRL_E_INVALID_ARG,
                  "serial_rig: reset: a real rig cannot be put into a given state (x0 must be NULL); it starts "
                  "from whatever state the process is in");
    require_pointer(x, "reset: x");
    require_pointer(y, "reset: y");
    const auto m = plant->rig->reset();
    x[0] = m.x1;
    x[1] = m.x2;
    y[0] = m.x2;
    return AIDRL_OK;
  });
}

aidrl_status plant_step(aidrl_plant *plant, const double *u, uint32_t nu, double *x, double *y,
                        double *u_applied) {
  return aidrl::plugin::guarded(plant->last_error, [&] {
    require_pointer(u, "step: u");
    require_pointer(x, "step: x");
    require_pointer(y, "step: y");
    require_pointer(u_applied, "step: u_applied");
    aidrl::plugin::check_length("serial_rig: step: u", nu, 1);
    const auto r = plant->rig->step(u[0]);
    x[0] = r.measurement.x1;
    x[1] = r.measurement.x2;
    y[0] = r.measurement.x2;
    u_applied[0] = r.u_applied;
    return AIDRL_OK;
  });
}

aidrl_status plant_safe_stop(aidrl_plant *plant) {
  return aidrl::plugin::guarded(plant->last_error, [&] {
    plant->rig->safe_stop();
    return AIDRL_OK;
  });
}

const aidrl_plant_api kApi = {
    sizeof(aidrl_plant_api), plant_create, plant_destroy,   plant_last_error, plant_info,
    plant_reset,             plant_step,   plant_safe_stop, nullptr,
};

const aidrl_plugin_descriptor kDescriptor = {
    sizeof(aidrl_plugin_descriptor),
    AIDRL_ABI_MAJOR,
    AIDRL_ABI_MINOR,
    AIDRL_KIND_PLANT,
    "serial_rig",
    "0.1.0",
    "A real double-tank rig on a serial line (termios): real-time sampling, calibrated level sensors, "
    "retries and reconnects, pump stopped on every exit path",
    aidrl::serial_rig::rig_schema_size(),
    aidrl::serial_rig::rig_schema(),
    &kApi,
};

}  // namespace

const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) {
  (void)host_abi_minor;  // minor 0 has nothing to leave out for older hosts
  return &kDescriptor;
}
