/**
 * @file heater_plugin.cpp
 * A heater as an aidrl plant plugin: a first-order thermal process with a
 * transport delay (docs/heater.md),
 *
 *     dT/dt = (-(T - T_ambient) + K * u(t - L)) / tau,    y = T (+ noise),
 *
 * temperature T in °C, heater power u in % saturated to [0, 100] %. The
 * input is held over each sample period (zero-order hold) and the delay is
 * a whole number d = L / Ts of samples, so the sampled model is exact:
 *
 *     T[k+1] = T_ambient + (T[k] - T_ambient) e^(-Ts/tau) + K (1 - e^(-Ts/tau)) u[k-d].
 *
 * The d inputs still in transit are states (u_delayed_j = u[k-j], the
 * input applied j samples before the coming one), so the plant is Markov in
 * its state and starts from any state a reset gives it. The host has
 * validated every parameter against the schema and the SDK has checked
 * every pointer and length; this file checks the relations between the
 * parameters and the values of x0 and u.
 */
#include <aidrl/sdk/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::kUnbounded;
using aidrl::sdk::real_param;
using aidrl::sdk::SeededRandom;

namespace {

/** The heater's input range in % and its safe input (heater off). */
constexpr double kPowerMin = 0.0;
constexpr double kPowerMax = 100.0;
constexpr double kPowerSafe = 0.0;

/** At most this many delay states (dead_time / sample_time). Each one is a
 *  state the learner observes, so a delay of hundreds of samples would make
 *  an observation of hundreds of entries; a longer dead time wants a longer
 *  sample time instead. */
constexpr int kMaxDelayStates = 64;

/** The model's parameters; the defaults are those of the schema (docs/heater.md says why). */
struct Parameters {
  double ambient = 20.0;             ///< T_ambient (°C): where the heater settles at 0 %
  double gain = 0.6;                 ///< K (°C/%): 100 % holds T_ambient + 60 °C
  double time_constant = 120;        ///< tau (s)
  double dead_time = 20;             ///< L (s), a whole number of sample periods
  double sample_time = 5;            ///< Ts (s)
  double process_noise_std = 0;      ///< °C added to T once per sample
  double measurement_noise_std = 0;  ///< °C added to the output y only
};
constexpr Parameters kDefaults{};

constexpr aidrl_param_info kParams[] = {
    real_param("ambient_temperature", kDefaults.ambient, -273.15, 1e4, "°C",
               "T_ambient: the temperature the process settles at with the heater off, the lower end of "
               "the nominal temperature range and the start of tracking runs."),
    real_param("gain", kDefaults.gain, 1e-6, 1e4, "°C/%",
               "K: steady-state temperature rise per % of heater power; 100 % holds T_ambient + 100 * K, "
               "the upper end of the nominal temperature range."),
    real_param("time_constant", kDefaults.time_constant, 1e-3, 1e7, "s",
               "tau: time constant of the first-order thermal lag."),
    real_param("dead_time", kDefaults.dead_time, 0.0, 1e7, "s",
               "L: transport delay between the heater power and the temperature; a whole multiple of "
               "sample_time, kept as dead_time / sample_time delay states (at most 64)."),
    real_param("sample_time", kDefaults.sample_time, 1e-3, 3600.0, "s",
               "Sample period: the heater power is held constant for this long per step."),
    real_param("process_noise_std", kDefaults.process_noise_std, 0.0, kUnbounded, "°C",
               "Standard deviation of Gaussian noise added to the temperature once per sample (0 = "
               "deterministic). Drawn from the reset seed."),
    real_param("measurement_noise_std", kDefaults.measurement_noise_std, 0.0, kUnbounded, "°C",
               "Standard deviation of Gaussian noise on the measured output y (the state T stays "
               "noise-free; 0 = none). Drawn from the reset seed."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

Parameters read_parameters(const aidrl_host *host) {
  const aidrl::sdk::Params params(host);
  Parameters p;
  p.ambient = params.real("ambient_temperature");
  p.gain = params.real("gain");
  p.time_constant = params.real("time_constant");
  p.dead_time = params.real("dead_time");
  p.sample_time = params.real("sample_time");
  p.process_noise_std = params.real("process_noise_std");
  p.measurement_noise_std = params.real("measurement_noise_std");
  return p;
}

/** d = dead_time / sample_time, refused unless it is a whole number of
 *  samples within kMaxDelayStates. */
int delay_states(const Parameters &p) {
  const double samples = p.dead_time / p.sample_time;
  const double whole = std::round(samples);
  if (std::abs(samples - whole) > 1e-9 * std::max(1.0, whole))
    throw Error(
        AIDRL_E_INVALID_ARG,
        "dead_time = " + format_number(p.dead_time) +
            " s is not a whole multiple of sample_time = " + format_number(p.sample_time) + " s (" +
            format_number(samples) + " samples); the delay is kept as whole samples: use dead_time = " +
            format_number(std::floor(samples) * p.sample_time) + " or " +
            format_number(std::ceil(samples) * p.sample_time) + " s, or a sample_time that divides it");
  if (whole > kMaxDelayStates)
    throw Error(AIDRL_E_INVALID_ARG, "dead_time / sample_time = " + format_number(whole) +
                                         " delay states is more than the " + std::to_string(kMaxDelayStates) +
                                         " this plant keeps; lengthen sample_time or shorten dead_time");
  return static_cast<int>(whole);
}

/** The aidrl_plant_info of a heater with d delay states, with the arrays it
 *  points to. The SDK's PlantInfoStore<NX, NY, NU> fixes n_state at compile
 *  time, and here it is a parameter (1 + d): a store sized for the largest
 *  d would need its n_state overwritten after link(), breaking the store's
 *  own agreement between its sizes and its arrays. So the heater owns
 *  arrays of its instance's size and fills the info itself. */
class HeaterInfo {
 public:
  HeaterInfo(const Parameters &p, int delay)
      : state_min_(1 + delay, kPowerMin), state_max_(1 + delay, kPowerMax) {
    state_min_[0] = output_min_[0] = p.ambient;
    state_max_[0] = output_max_[0] = p.ambient + p.gain * kPowerMax;
    // Tracking runs start at ambient temperature with the heater off for the
    // whole delay: the state the process rests in.
    state_start_.assign(1 + delay, kPowerSafe);
    state_start_[0] = p.ambient;
    name_states(delay);
    link(p.sample_time);
  }
  HeaterInfo(const HeaterInfo &) = delete;
  HeaterInfo &operator=(const HeaterInfo &) = delete;

  const aidrl_plant_info &info() const { return info_; }

 private:
  void name_states(int delay) {
    state_names_.emplace_back("T");
    for (int j = 1; j <= delay; ++j) state_names_.push_back("u_delayed_" + std::to_string(j));
    for (const std::string &name : state_names_) state_name_pointers_.push_back(name.c_str());
    state_unit_pointers_.assign(state_names_.size(), kPercent[0]);
    state_unit_pointers_[0] = kCelsius[0];
  }

  void link(double sample_time) {
    info_.struct_size = sizeof(aidrl_plant_info);
    info_.flags = AIDRL_PLANT_FLAG_SIMULATOR;
    info_.n_state = static_cast<uint32_t>(state_names_.size());
    info_.n_output = 1;
    info_.n_input = 1;
    info_.sample_time_s = sample_time;
    info_.input_min = input_min_;
    info_.input_max = input_max_;
    info_.input_safe = input_safe_;
    info_.state_min = state_min_.data();
    info_.state_max = state_max_.data();
    info_.output_min = output_min_;
    info_.output_max = output_max_;
    info_.state_names = state_name_pointers_.data();
    info_.state_units = state_unit_pointers_.data();
    info_.output_names = kTemperature;
    info_.output_units = kCelsius;
    info_.input_names = kPower;
    info_.input_units = kPercent;
    info_.state_start = state_start_.data();
  }

  static constexpr const char *kTemperature[] = {"T"};
  static constexpr const char *kCelsius[] = {"°C"};
  static constexpr const char *kPower[] = {"u"};
  static constexpr const char *kPercent[] = {"%"};

  double input_min_[1] = {kPowerMin}, input_max_[1] = {kPowerMax}, input_safe_[1] = {kPowerSafe};
  double output_min_[1] = {}, output_max_[1] = {};
  std::vector<double> state_min_, state_max_, state_start_;
  std::vector<std::string> state_names_;  ///< "T", "u_delayed_1" ... "u_delayed_d"
  std::vector<const char *> state_name_pointers_, state_unit_pointers_;
  aidrl_plant_info info_{};
};

/** One heater: the exact discretisation of its parameters, its temperature,
 *  the inputs in transit and the generator of the running episode. */
class Heater {
 public:
  explicit Heater(const aidrl_host *host) : Heater(read_parameters(host)) {}

  const aidrl_plant_info &info() const { return shape_.info(); }

  void reset(uint64_t seed, const double *x0, double *x, double *y) {
    if (x0 != nullptr) check_state(x0);
    // Everything that can fail is checked above: a refused reset leaves
    // the instance as it was.
    random_ = SeededRandom(seed);
    if (x0 != nullptr) {
      temperature_ = x0[0];
      in_transit_.assign(x0 + 1, x0 + 1 + in_transit_.size());
    } else {
      draw_state();
    }
    write_state(x, y);
  }

  void step(const double *u, double *x, double *y, double *u_applied) {
    if (!std::isfinite(u[0]))
      throw Error(AIDRL_E_INVALID_ARG, "u = " + format_number(u[0]) +
                                           " % is not finite; give a heater power (saturated to [0, 100] %)");
    const double power = std::clamp(u[0], kPowerMin, kPowerMax);
    const double acting = in_transit_.empty() ? power : in_transit_.back();  // u[k - d]
    temperature_ = p_.ambient + (temperature_ - p_.ambient) * decay_ + p_.gain * (1.0 - decay_) * acting;
    if (p_.process_noise_std > 0.0) temperature_ += p_.process_noise_std * random_.normal();
    if (!in_transit_.empty()) {
      std::copy_backward(in_transit_.begin(), in_transit_.end() - 1, in_transit_.end());
      in_transit_.front() = power;
    }
    write_state(x, y);
    u_applied[0] = power;
  }

 private:
  explicit Heater(const Parameters &p)
      : p_(p),
        decay_(std::exp(-p.sample_time / p.time_constant)),
        in_transit_(static_cast<std::size_t>(delay_states(p)), kPowerSafe),
        shape_(p, static_cast<int>(in_transit_.size())) {}

  /** x0 = [T, u_delayed_1 .. u_delayed_d]: a finite temperature and inputs
   *  the plant could have applied. */
  void check_state(const double *x0) const {
    if (!std::isfinite(x0[0]))
      throw Error(AIDRL_E_INVALID_ARG, "x0[0] = " + format_number(x0[0]) + " °C is not a finite temperature");
    for (std::size_t j = 1; j <= in_transit_.size(); ++j)
      if (!(x0[j] >= kPowerMin && x0[j] <= kPowerMax))
        throw Error(AIDRL_E_INVALID_ARG,
                    "x0[" + std::to_string(j) + "] = " + format_number(x0[j]) + " % (u_delayed_" +
                        std::to_string(j) +
                        ") is not a heater power the plant could have applied: it must lie in [0, 100] %");
  }

  /** A start drawn from the nominal ranges: T and each input in transit uniform. */
  void draw_state() {
    const aidrl_plant_info &i = shape_.info();
    temperature_ = random_.uniform(i.state_min[0], i.state_max[0]);
    for (double &u : in_transit_) u = random_.uniform(kPowerMin, kPowerMax);
  }

  void write_state(double *x, double *y) {
    x[0] = temperature_;
    std::copy(in_transit_.begin(), in_transit_.end(), x + 1);
    y[0] = temperature_;
    if (p_.measurement_noise_std > 0.0) y[0] += p_.measurement_noise_std * random_.normal();
  }

  Parameters p_;
  /** e^(-Ts/tau): the fraction of T - T_ambient left after one sample. */
  double decay_;
  /** Temperature T (°C). */
  double temperature_ = 0.0;
  /** The inputs in transit (%), newest first: in_transit_[j - 1] = u[k - j]. */
  std::vector<double> in_transit_;
  /** Generator of the running episode (random start, noise). */
  SeededRandom random_;
  /** Sizes, ranges, names and start state returned by info(). */
  HeaterInfo shape_;
};

constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<Heater>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PLANT, "heater", "0.1.0",
    "A heater: first-order thermal lag with a transport delay kept as states (exact zero-order-hold "
    "sampling), temperature in °C, power in % saturated to [0, 100] %, optional noise",
    kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
