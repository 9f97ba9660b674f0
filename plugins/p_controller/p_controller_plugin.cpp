/**
 * @file p_controller_plugin.cpp
 * The P prior of docs/canonical-task.md as an aidrl prior plugin, one loop
 * per input (prior_loops.hpp):
 *
 *     u_k = kp_k * (r_j - y_j) + u0_k        with j = pairing[k]
 *
 * with kp = 2 V/cm and u0 = 5 V by default (one value broadcasts to every
 * loop; the units are the plant's: input unit per output unit for kp, input
 * unit for u0). The paper prints a minus sign in front of kp; with the
 * double tank that drives the level away from the set point (more pump
 * voltage raises the level), so it is a typo and is not reproduced. The
 * prior needs a plant with as many outputs as inputs. For export,
 * describe_law() gives the law in plugin.h's PI-loop form with ki = 0.
 */
#include <aidrl/sdk/sdk.hpp>

#include <prior_loops.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using aidrl::sdk::bool_param;
using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::int_list_param;
using aidrl::sdk::kUnbounded;
using aidrl::sdk::real_list_param;

namespace {

constexpr aidrl_param_info kParams[] = {
    real_list_param(
        "kp", "2", -kUnbounded, kUnbounded, "input unit per output unit",
        "Proportional gain of each loop, from the error r - y of its output to its input (V/cm "
        "on the double tank); one value per input, or one for every loop. get_param reads loop k's "
        "as kp[k] (kp: loop 0)."),
    real_list_param("u0", "5", -kUnbounded, kUnbounded, "input unit",
                    "Input offset of each loop: its input at zero error (the paper's feed-forward "
                    "voltage, 5 V, on the double tank); one value per input, or one for every loop."),
    int_list_param("pairing", "", 0, 1e6, "",
                   "For each input k, the index of the output whose error drives it; every output "
                   "drives exactly one input. Empty (the default): output k drives input k."),
    bool_param("clamp", false,
               "When true, limit u to the plant's input bounds; by default the plant saturates instead, "
               "which leaves room for a residual learner."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

/** The per-loop values of parameter name. Its schema range is unbounded,
 *  which admits an infinite value, and an infinite gain gives no usable
 *  input. */
std::vector<double> read_finite_per_loop(const aidrl::sdk::Params &params, const char *name, uint32_t n) {
  const std::vector<double> given = params.list(name);
  for (std::size_t i = 0; i < given.size(); ++i)
    if (!std::isfinite(given[i]))
      throw Error(AIDRL_E_INVALID_ARG, std::string("parameter '") + name +
                                           (given.size() == 1 ? "" : "[" + std::to_string(i) + "]") +
                                           "' must be finite, got " + format_number(given[i]));
  return aidrl::prior_loops::per_loop(name, given, n);
}

/** One P prior: its loops and, when clamping, a copy of the input bounds. */
class PController {
 public:
  PController(const aidrl_host *host, const aidrl_plant_info &plant)
      : loops_(plant.n_input), sample_time_s_(plant.sample_time_s) {
    if (plant.n_output != plant.n_input || plant.n_input == 0)
      throw Error(AIDRL_E_INVALID_ARG,
                  "needs a plant with as many outputs as inputs (one P loop per input), got n_output = " +
                      std::to_string(plant.n_output) + " and n_input = " + std::to_string(plant.n_input));
    const aidrl::sdk::Params params(host);
    kp_ = read_finite_per_loop(params, "kp", loops_);
    u0_ = read_finite_per_loop(params, "u0", loops_);
    pairing_ = aidrl::prior_loops::read_pairing(params, plant.n_input, plant.n_output);
    if (params.boolean("clamp")) keep_input_bounds(plant);
  }

  /** A P law has no memory: nothing to clear. */
  void reset() {}

  /** u from y and r; the law does not use the state x. */
  void compute(const double * /*x*/, const double *y, const double *r, double *u) {
    for (uint32_t j = 0; j < loops_; ++j)
      if (!std::isfinite(y[j]) || !std::isfinite(r[j]))
        throw Error(AIDRL_E_INVALID_ARG, "channel " + std::to_string(j) + ": y = " + format_number(y[j]) +
                                             ", r = " + format_number(r[j]) + " must be finite");
    for (uint32_t k = 0; k < loops_; ++k) {
      const uint32_t j = pairing_[k];
      const double uk = kp_[k] * (r[j] - y[j]) + u0_[k];
      u[k] = u_min_.empty() ? uk : std::min(std::max(uk, u_min_[k]), u_max_[k]);
    }
  }

  /** The P law as a PI law without integral action: ki = 0, no
   *  anti-windup, bounds only when clamping. */
  void describe_law(aidrl_prior_law &law) {
    if (!(sample_time_s_ > 0.0) || !std::isfinite(sample_time_s_))
      throw Error(AIDRL_E_UNSUPPORTED, "the plant's sample_time_s is " + format_number(sample_time_s_) +
                                           "; a law description needs a finite sample time > 0 (the P law "
                                           "runs without one, but an export cannot)");
    description_.pairing.assign(pairing_.begin(), pairing_.end());
    description_.kp = kp_;
    description_.ki.assign(loops_, 0.0);
    description_.u0 = u0_;
    description_.u_min = u_min_.empty() ? std::vector<double>(loops_, -HUGE_VAL) : u_min_;
    description_.u_max = u_max_.empty() ? std::vector<double>(loops_, HUGE_VAL) : u_max_;
    description_.anti_windup = AIDRL_ANTI_WINDUP_NONE;
    description_.sample_time_s = sample_time_s_;
    description_.clamp = !u_min_.empty();
    description_.fill(law);
  }

  /** "kp", "u0" (loop 0) or "kp[k]", "u0[k]" (loop k). */
  double get_param(const char *name) const {
    const auto loop_name = aidrl::prior_loops::parse_loop_name(name);
    if (loop_name && loop_name->parameter == "kp") return aidrl::prior_loops::loop_value(*loop_name, kp_);
    if (loop_name && loop_name->parameter == "u0") return aidrl::prior_loops::loop_value(*loop_name, u0_);
    throw Error(AIDRL_E_INVALID_ARG,
                std::string("no real parameter '") + name + "' (kp, u0; kp[k], u0[k] for loop k)");
  }

 private:
  void keep_input_bounds(const aidrl_plant_info &plant) {
    if (plant.input_min == nullptr || plant.input_max == nullptr)
      throw Error(AIDRL_E_INVALID_ARG, "clamp = true needs the plant's input bounds, and its info has none");
    u_min_.assign(plant.input_min, plant.input_min + loops_);
    u_max_.assign(plant.input_max, plant.input_max + loops_);
  }

  /** Number of P loops (= n_input = n_output). */
  uint32_t loops_;
  /** Proportional gain of each loop (input unit per output unit). */
  std::vector<double> kp_;
  /** Input of each loop at zero error (input unit). */
  std::vector<double> u0_;
  /** pairing_[k]: the output whose error drives input k. */
  std::vector<uint32_t> pairing_;
  /** Input bounds per input when clamping; empty otherwise. */
  std::vector<double> u_min_, u_max_;
  /** The plant's sample period (s): unused by the law, part of its description. */
  double sample_time_s_;
  /** What the last describe_law() pointed the host at. */
  aidrl::sdk::LawDescription description_;
};

constexpr aidrl_prior_api kApi = aidrl::sdk::prior_api<PController>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PRIOR, "p_controller", "0.2.0",
    "Proportional prior controller u_k = kp_k*(r_j - y_j) + u0_k, one loop per input, j = pairing[k]",
    kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
