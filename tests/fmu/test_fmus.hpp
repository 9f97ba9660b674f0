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

}  // namespace aidrl::test_fmus

#endif  // AIDRL_TESTS_FMU_TEST_FMUS_HPP
