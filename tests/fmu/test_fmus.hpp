/**
 * @file test_fmus.hpp
 * Where the test FMUs of tests/fmu are built and what the event-test model
 * computes, for every test that loads them. Tests compile with
 * AIDRL_TEST_FMU_DIR (tests/fmu/CMakeLists.txt sets it, or link the
 * aidrl_test_fmu_paths target) and depend on the target aidrl_test_fmus.
 */
#ifndef AIDRL_TESTS_FMU_TEST_FMUS_HPP
#define AIDRL_TESTS_FMU_TEST_FMUS_HPP

#include <cmath>
#include <string>

#ifndef AIDRL_TEST_FMU_DIR
#error "compile with -DAIDRL_TEST_FMU_DIR=\"<build>/test_fmus\" (link aidrl_test_fmu_paths)"
#endif

namespace aidrl::test_fmus {

/** The folder holding every <name>.fmu. */
inline std::string fmu_dir() { return AIDRL_TEST_FMU_DIR; }

/** The archive of test FMU `name` (e.g. "double_tank_cs2"). */
inline std::string fmu_path(const std::string &name) { return fmu_dir() + "/" + name + ".fmu"; }

/** The working models. The double tanks reproduce DoubleTankModel (c1 = c2 = 0.0019,
 *  g = 981, k = 0.12; CS: RK4, 10 substeps, clamp at 0); step size 2 s. */
inline constexpr const char *kDoubleTankCs2 = "double_tank_cs2";
inline constexpr const char *kDoubleTankMe2 = "double_tank_me2";
inline constexpr const char *kDoubleTankCs3 = "double_tank_cs3";
inline constexpr const char *kOverflowTankMe2 = "overflow_tank_me2";
/** The event models (ME2, step size 1 s): dx/dt = u + a with a time event at
 *  t_e; dx/dt = u + 1 + mode with a step event at the n-th integrator step;
 *  dx/dt = u asking to terminate at t_stop. */
inline constexpr const char *kTimeEventMe2 = "time_event_me2";
inline constexpr const char *kStepEventMe2 = "step_event_me2";
inline constexpr const char *kTerminateMe2 = "terminate_me2";
/** The time event model whose event iteration never settles: newDiscreteStatesNeeded
 *  forever, or the current time announced as the next time event forever. */
inline constexpr const char *kEndlessEventsMe2 = "endless_events_me2";
inline constexpr const char *kStaleTimeEventMe2 = "stale_time_event_me2";
/** The double tank CS2 whose input u has no min or max in modelDescription.xml. */
inline constexpr const char *kNoInputBoundsCs2 = "no_input_bounds_cs2";

/** A broken fixture and how it is broken. */
struct BrokenFixture {
  const char *name;
  const char *fault;
};

/** Every broken fixture; all but the last two are the double tank CS2 with one fault. */
inline constexpr BrokenFixture kBrokenFixtures[] = {
    {"no_model_description", "the archive has no modelDescription.xml"},
    {"bad_xml", "modelDescription.xml is truncated in the middle of an element"},
    {"no_linux_binary", "the only binary is binaries/win64/no_linux_binary.dll"},
    {"no_binaries", "the archive has modelDescription.xml and no binaries folder"},
    {"instantiate_fails", "fmi2Instantiate logs an error (logStatusError) and returns NULL"},
    {"guid_mismatch", "the XML's GUID is not the binary's: fmi2Instantiate logs it and returns NULL"},
    {"dostep_error", "fmi2DoStep returns fmi2Error on the 4th step, logged with category logStatusError"},
    {"dostep_crash", "fmi2DoStep writes through a null pointer (SIGSEGV) on its first call"},
    {"missing_symbol", "the binary does not export fmi2DoStep"},
    {"version_mismatch",
     "modelDescription.xml says fmiVersion 3.0 (binaries/x86_64-linux) but the binary is FMI 2.0 (fmi2* symbols)"},
};

/** overflow_tank_me2: one tank, dh/dt = q_in - c*sqrt(h) below the rim, a state
 *  event (indicator h - rim) where the level reaches the rim, then the level
 *  stays at the rim while the net inflow is positive. Start values below. */
namespace overflow {
inline constexpr double kStartLevel = 2.0;  ///< h start (cm)
inline constexpr double kRim = 8.0;         ///< rim (cm)
inline constexpr double kInflow = 0.7;      ///< q_in start (cm/s)
inline constexpr double kOutflow = 0.0;     ///< c start: no outflow, so h(t) = h0 + q_in*t
inline constexpr double kStepSize = 1.0;    ///< DefaultExperiment stepSize (s)
/** (rim - h0)/q_in = 6/0.7 = 8.571428571428571 s: inside the 9th step, [8, 9) s. */
inline constexpr double kCrossingTime = (kRim - kStartLevel) / kInflow;

/** The time the level reaches the rim from h0 with constant q_in and outflow c,
 *  exact: with s = sqrt(h), dt = 2s ds/(q - c s), so
 *  t* = (2/c)(sqrt(h0) - sqrt(rim)) + (2q/c^2) ln((q - c sqrt(h0))/(q - c sqrt(rim))),
 *  and (rim - h0)/q for c = 0. Infinite when the level settles below the rim
 *  (q <= c sqrt(rim)). */
inline double crossing_time(double h0, double rim, double q, double c) {
  if (c == 0.0) return (rim - h0) / q;
  const double s0 = std::sqrt(h0), sr = std::sqrt(rim);
  if (q <= c * sr) return INFINITY;
  return 2.0 / c * (s0 - sr) + 2.0 * q / (c * c) * std::log((q - c * s0) / (q - c * sr));
}
}  // namespace overflow

/** time_event_me2: dx/dt = u + a, a = 1 before t_e and -1 from t_e on. */
namespace time_event {
inline constexpr double kSwitchTime = 3.3;  ///< t_e start (s): not a multiple of any substep used
/** x(t) from x0 at u held constant: exact for an integrator stopping at t_e. */
inline double x_at(double x0, double u, double t_e, double t) {
  return x0 + u * t + std::fmin(t, t_e) - std::fmax(t - t_e, 0.0);
}
}  // namespace time_event

}  // namespace aidrl::test_fmus

#endif  // AIDRL_TESTS_FMU_TEST_FMUS_HPP
