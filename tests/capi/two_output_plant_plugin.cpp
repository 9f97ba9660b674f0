/**
 * @file two_output_plant_plugin.cpp
 * Test fixture: a plant with two outputs in different units ("°C" and
 * "kPa") and two inputs in different units ("%" and "mA"), nothing like the
 * double tank, so a test can check that the C API and the CLI report the
 * plant's own names and units and the figures of each output.
 * Its states follow the inputs within one sample (x = u after a step), and
 * its outputs are its states: without a prior or learner the host applies
 * the middle of each input range (50 %, 10 mA), so every error after the
 * first step is exactly |r_i - middle_i|.
 */
#include <aidrl/sdk/sdk.hpp>

namespace {

class TwoOutputPlant {
 public:
  explicit TwoOutputPlant(const aidrl_host * /*host*/) {
    shape_.input_max[0] = 100.0;  // heater power, %
    shape_.input_max[1] = 20.0;   // pump current, mA
    shape_.state_max[0] = shape_.output_max[0] = 100.0;
    shape_.state_max[1] = shape_.output_max[1] = 50.0;
    shape_.link(AIDRL_PLANT_FLAG_SIMULATOR, 1.0,
                {{"T", "p"}, {"°C", "kPa"}, {"T", "p"}, {"°C", "kPa"}, {"heat", "pump"}, {"%", "mA"}});
    shape_.set_state_start({20.0, 0.0});
  }

  const aidrl_plant_info &info() const { return shape_.info; }

  void reset(uint64_t /*seed*/, const double *x0, double *x, double *y) {
    for (int i = 0; i < 2; ++i) x_[i] = x0 != nullptr ? x0[i] : shape_.state_start[i];
    write(x, y);
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    for (int i = 0; i < 2; ++i) {
      const double saturated = u[i] < 0.0 ? 0.0 : (u[i] > shape_.input_max[i] ? shape_.input_max[i] : u[i]);
      x_[i] = u_applied[i] = saturated;
    }
    write(x, y);
  }

 private:
  void write(double *x, double *y) const {
    for (int i = 0; i < 2; ++i) x[i] = y[i] = x_[i];
  }

  double x_[2] = {0.0, 0.0};
  aidrl::sdk::PlantInfoStore<2, 2, 2> shape_;
};

constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<TwoOutputPlant>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PLANT, "capi_two_outputs", "0.1.0",
    "Test fixture: two outputs in degrees Celsius and kPa, two inputs in % and mA; x follows u", &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
