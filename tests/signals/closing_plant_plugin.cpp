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
#include <aidrl/sdk/sdk.hpp>

#include <string>

namespace {

const char *const kStateNames[] = {"x1", "x2"};
const char *const kStateUnits[] = {"cm", "cm"};
const char *const kOutputNames[] = {"x2"};
const char *const kOutputUnits[] = {"cm"};
const char *const kInputNames[] = {"u"};
const char *const kInputUnits[] = {"V"};

class ClosingPlant {
 public:
  explicit ClosingPlant(const aidrl_host *host) : host_(host) {
    shape_.input_max[0] = 10.0;
    shape_.state_max[0] = shape_.state_max[1] = shape_.output_max[0] = 10.0;
    shape_.link(CLOSING_PLANT_FLAGS, CLOSING_PLANT_BAD_INFO ? 0.0 : 1.0,
                {kStateNames, kStateUnits, kOutputNames, kOutputUnits, kInputNames, kInputUnits});
  }
  ~ClosingPlant() { note("destroy"); }
  ClosingPlant(const ClosingPlant &) = delete;
  ClosingPlant &operator=(const ClosingPlant &) = delete;

  const aidrl_plant_info &info() const { return shape_.info; }

  void reset(uint64_t /*seed*/, const double *x0, double *x, double *y) {
    if (x0 != nullptr) {
      x_[0] = x0[0];
      x_[1] = x0[1];
    }
    write_state(x, y);
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    ++steps_;
    note("step " + std::to_string(steps_));
    x_[1] = x_[0];
    x_[0] = u[0];
    write_state(x, y);
    u_applied[0] = u[0];
  }

  void safe_stop() { note("safe_stop"); }

 private:
  void note(const std::string &what) const {
    if (host_->log != nullptr) host_->log(host_->ctx, AIDRL_LOG_INFO, what.c_str());
  }
  void write_state(double *x, double *y) const {
    x[0] = x_[0];
    x[1] = x_[1];
    y[0] = x_[1];
  }

  const aidrl_host *host_;
  double x_[2] = {0.0, 0.0};
  unsigned long steps_ = 0;
  aidrl::sdk::PlantInfoStore<2, 1, 1> shape_;
};

constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<ClosingPlant>();

constexpr aidrl_plugin_descriptor kDescriptor =
    aidrl::sdk::make_descriptor(AIDRL_KIND_PLANT, CLOSING_PLANT_NAME, "0.1.0",
                                "Test fixture: logs every step, safe_stop and destroy the host calls", &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
