/**
 * @file fmi2_model_exchange.cpp
 * FMI 2.0 model exchange, integrated by the plugin: classical RK4 with a
 * fixed number of substeps per communication step (as the double tank
 * does), the event indicators checked after every substep, a state event
 * located by bisection to event_tolerance and handled in event mode with
 * the fmi2NewDiscreteStates loop, time events (nextEventTime) stepped to
 * exactly, and step events (fmi2CompletedIntegratorStep) honoured.
 */
#include "fmi2_library.hpp"
#include "fmu_simulation.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <cstdio>

using aidrl::sdk::Error;
using aidrl::sdk::format_number;

namespace aidrl::fmu {
namespace {

/** Most fmi2NewDiscreteStates calls one event may take (an FMU that never
 *  settles would hang the host). */
constexpr int kMaxEventIterations = 1000;

using Vector = std::vector<double>;

/** Whether an event indicator changed its domain (z > 0 versus z <= 0, as
 *  FMI 2.0 defines a state event) between before and after. */
int crossed(const Vector &before, const Vector &after) {
  for (std::size_t i = 0; i < before.size(); ++i)
    if ((before[i] > 0.0) != (after[i] > 0.0)) return static_cast<int>(i);
  return -1;
}

class Fmi2ModelExchange final : public FmuSimulation {
 public:
  explicit Fmi2ModelExchange(const SimulationSetup &setup)
      : instance_(setup, fmi2ModelExchange),
        api_(instance_.api()),
        input_vrs_(setup.input_vrs),
        substeps_(setup.substeps),
        tolerance_(setup.event_tolerance),
        log_(*setup.log),
        x_(setup.md->continuous_states.size()),
        z_(setup.md->n_event_indicators) {}

  void reset(const std::vector<StartValue> &starts) override {
    time_ = 0.0;
    clock_.restart();
    next_event_defined_ = false;
    instance_.start_episode(starts);
    // fmi2ExitInitializationMode leaves the FMU in event mode.
    event_iteration(false);
  }

  void step(const double *u, double h) override {
    const double t0 = clock_.now();
    at(t0);
    if (!input_vrs_.empty()) {
      instance_.set_real(input_vrs_, u);
      // A jump of an input may switch a mode at once.
      Vector z(z_.size());
      indicators(z);
      if (crossed(z_, z) >= 0)
        event_iteration(true);
      else
        z_ = z;
    }
    // The last substep ends on the communication point itself, where an
    // FMU's periodic time events fall.
    const double dt = h / substeps_, t1 = clock_.next(h);
    for (int k = 1; k <= substeps_; ++k) advance_to(k == substeps_ ? t1 : t0 + k * dt);
    clock_.advance(h);
    time_ = t1;
  }

  void read(const std::vector<uint32_t> &vrs, double *out) override { instance_.get_real(vrs, out); }

  double time() const override { return time_; }

 private:
  /** Sets time and the continuous states: the FMU's state is (t, x). */
  void set_point(double t, const Vector &x) {
    FmuBinary &b = instance_.binary();
    b.at_time(t);
    const fmi2Component c = instance_.component();
    b.call("fmi2SetTime", [&] { return api_.set_time(c, t); });
    if (!x.empty())
      b.call("fmi2SetContinuousStates", [&] { return api_.set_continuous_states(c, x.data(), x.size()); });
  }

  void at(double t) {
    set_point(t, x_);
    time_ = t;
  }

  void derivatives(double t, const Vector &x, Vector &dx) {
    set_point(t, x);
    const fmi2Component c = instance_.component();
    instance_.binary().call("fmi2GetDerivatives",
                            [&] { return api_.get_derivatives(c, dx.data(), dx.size()); });
  }

  void indicators(Vector &z) {
    if (z.empty()) return;
    const fmi2Component c = instance_.component();
    instance_.binary().call("fmi2GetEventIndicators",
                            [&] { return api_.get_event_indicators(c, z.data(), z.size()); });
  }

  /** One classical RK4 step of length dt from (t, x). */
  Vector rk4(double t, const Vector &x, double dt) {
    const std::size_t n = x.size();
    Vector k1(n), k2(n), k3(n), k4(n), tmp(n);
    derivatives(t, x, k1);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * dt * k1[i];
    derivatives(t + 0.5 * dt, tmp, k2);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * dt * k2[i];
    derivatives(t + 0.5 * dt, tmp, k3);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + dt * k3[i];
    derivatives(t + dt, tmp, k4);
    Vector out(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return out;
  }

  /** Integrates from time_ to target, stopping at time and state events. */
  void advance_to(double target) {
    // Time events handled without time moving on: an FMU that keeps
    // announcing the current time (or a past one) would hang the host.
    int events_here = 0;
    while (time_ < target) {
      if (next_event_defined_ && next_event_time_ <= time_) {
        if (++events_here > kMaxEventIterations) stale_time_event();
        event_iteration(true);
        continue;
      }
      events_here = 0;
      // A time event at target itself is handled here too, so the outputs
      // at a sample time are the event's right limit, as a co-simulation
      // FMU's are at a communication point.
      const bool to_time_event = next_event_defined_ && next_event_time_ <= target;
      const double t_end = to_time_event ? next_event_time_ : target;
      Vector x_end = rk4(time_, x_, t_end - time_);
      set_point(t_end, x_end);
      Vector z_end(z_.size());
      indicators(z_end);
      if (const int i = crossed(z_, z_end); i >= 0) {
        locate_state_event(t_end, std::move(x_end), i);
        continue;
      }
      time_ = t_end;
      x_ = std::move(x_end);
      z_ = std::move(z_end);
      completed_integrator_step();
      if (to_time_event) event_iteration(true);
    }
  }

  /** Bisects [time_, t_b] (an indicator crossed in it) down to the
   *  tolerance, then handles the event at the right end, the first point
   *  known to lie past the crossing. */
  void locate_state_event(double t_b, Vector x_b, int indicator) {
    double t_a = time_;
    Vector x_a = x_, z_a = z_, z_m(z_.size());
    while (t_b - t_a > tolerance_) {
      const double t_m = 0.5 * (t_a + t_b);
      if (t_m <= t_a || t_m >= t_b) break;  // no double between them
      Vector x_m = rk4(t_a, x_a, t_m - t_a);
      set_point(t_m, x_m);
      indicators(z_m);
      if (crossed(z_a, z_m) >= 0) {
        t_b = t_m;
        x_b = std::move(x_m);
      } else {
        t_a = t_m;
        x_a = std::move(x_m);
        z_a = z_m;
      }
    }
    set_point(t_b, x_b);
    time_ = t_b;
    x_ = std::move(x_b);
    char text[160];
    std::snprintf(text, sizeof text, "state event located at t = %.17g s (event indicator %d, width %.3g s)",
                  t_b, indicator, t_b - t_a);
    log_.write(AIDRL_LOG_DEBUG, text);
    completed_integrator_step();
    event_iteration(true);
  }

  void completed_integrator_step() {
    fmi2Boolean enter = fmi2False, terminate = fmi2False;
    const fmi2Component c = instance_.component();
    instance_.binary().call("fmi2CompletedIntegratorStep",
                            [&] { return api_.completed_integrator_step(c, fmi2True, &enter, &terminate); });
    if (terminate != fmi2False) terminated();
    if (enter != fmi2False) event_iteration(true);
  }

  /** Event mode: the fmi2NewDiscreteStates loop until the FMU settles,
   *  then back to continuous time with the states and indicators read. */
  void event_iteration(bool enter) {
    FmuBinary &b = instance_.binary();
    const fmi2Component c = instance_.component();
    if (enter) b.call("fmi2EnterEventMode", [&] { return api_.enter_event_mode(c); });
    fmi2EventInfo info{};
    info.newDiscreteStatesNeeded = fmi2True;
    for (int i = 0; info.newDiscreteStatesNeeded != fmi2False; ++i) {
      if (i == kMaxEventIterations)
        throw Error(AIDRL_E_INTERNAL, "the FMU's event iteration at t = " + format_number(time_) +
                                          " s did not settle after " + std::to_string(kMaxEventIterations) +
                                          " fmi2NewDiscreteStates calls; the model chatters: fix the model");
      info = fmi2EventInfo{};
      b.call("fmi2NewDiscreteStates", [&] { return api_.new_discrete_states(c, &info); });
      if (info.terminateSimulation != fmi2False) terminated();
    }
    b.call("fmi2EnterContinuousTimeMode", [&] { return api_.enter_continuous_time_mode(c); });
    next_event_defined_ = info.nextEventTimeDefined != fmi2False;
    next_event_time_ = info.nextEventTime;
    if (!x_.empty())
      b.call("fmi2GetContinuousStates", [&] { return api_.get_continuous_states(c, x_.data(), x_.size()); });
    indicators(z_);
  }

  [[noreturn]] void stale_time_event() const {
    throw Error(AIDRL_E_INTERNAL,
                "the FMU announced its next time event at t = " + format_number(next_event_time_) +
                    " s, not after the current time t = " + format_number(time_) + " s, " +
                    std::to_string(kMaxEventIterations) +
                    " times in a row; fmi2EventInfo.nextEventTime must lie in the future: fix "
                    "the model");
  }

  [[noreturn]] void terminated() const {
    throw Error(AIDRL_E_INTERNAL,
                "the FMU asked to terminate the simulation at t = " + format_number(time_) + " s" +
                    quoted_fmu_log(log_) +
                    "; the model left its valid range: see its message, or shorten the episode");
  }

  Fmi2Instance instance_;
  const Fmi2Api &api_;
  std::vector<uint32_t> input_vrs_;
  int substeps_;
  double tolerance_;
  FmuLog &log_;
  Vector x_, z_;
  double time_ = 0.0;
  CommunicationClock clock_;  ///< the communication points; time_ is the integrator's
  bool next_event_defined_ = false;
  double next_event_time_ = 0.0;
};

}  // namespace

std::unique_ptr<FmuSimulation> open_fmi2_model_exchange(const SimulationSetup &setup) {
  return std::make_unique<Fmi2ModelExchange>(setup);
}

}  // namespace aidrl::fmu
