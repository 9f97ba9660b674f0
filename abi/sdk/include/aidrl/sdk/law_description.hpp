/**
 * @file law_description.hpp
 * The storage behind a prior's describe_law() (plugin.h, ABI 1.2): the
 * per-loop arrays an aidrl_prior_law points to. The ABI lends the host these
 * arrays until the next call on the instance, so the prior keeps one
 * LawDescription as a member, sets it from its law on every describe_law()
 * and points the struct at it with fill().
 */
#ifndef AIDRL_SDK_LAW_DESCRIPTION_HPP
#define AIDRL_SDK_LAW_DESCRIPTION_HPP

#include <aidrl/plugin.h>

#include <cstdint>
#include <vector>

namespace aidrl::sdk {

/** A law in the AIDRL_LAW_PI_LOOPS form; every vector has one value per
 *  loop, except start_input, which is empty when the law has no bumpless
 *  start. */
struct LawDescription {
  std::vector<double> pairing;  ///< output index driving each loop (integral values)
  std::vector<double> kp, ki, u0;
  std::vector<double> u_min, u_max;  ///< +-HUGE_VAL where nothing compares with a bound
  std::vector<double> start_input;   ///< empty: no bumpless start
  int32_t anti_windup = AIDRL_ANTI_WINDUP_NONE;
  double tracking_gain = 0.0;  ///< 1/s, back-calculation only
  double sample_time_s = 0.0;  ///< Ts of the integrator
  bool clamp = false;

  /** Points law (a struct of this plugin's sizeof, as the table wrapper of
   *  plugin_table.hpp hands it) at the arrays and sets its scalars; n_loops
   *  is kp.size(). Valid until this object changes. */
  void fill(aidrl_prior_law &law) const noexcept {
    law.form = AIDRL_LAW_PI_LOOPS;
    law.n_loops = static_cast<uint32_t>(kp.size());
    law.anti_windup = anti_windup;
    law.pairing = pairing.data();
    law.kp = kp.data();
    law.ki = ki.data();
    law.u0 = u0.data();
    law.u_min = u_min.data();
    law.u_max = u_max.data();
    law.start_input = start_input.empty() ? nullptr : start_input.data();
    law.tracking_gain = tracking_gain;
    law.sample_time_s = sample_time_s;
    law.clamp = clamp ? 1 : 0;
    law.reserved0 = 0;
  }
};

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_LAW_DESCRIPTION_HPP
