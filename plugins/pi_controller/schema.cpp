/**
 * @file schema.cpp
 * The parameter table of the pi_controller prior.
 *
 * The default gains come from a tuning run on the canonical double-tank task
 * (docs/canonical-task.md), kept off the evaluation set: direct_l + sbplx, 800
 * evaluations, tune_u0 on, conditional anti-windup, from the P prior's gains
 * (kp 2, ki 0, u0 5), over 100 episodes of 200 steps drawn like the training
 * task (r, x1, x2 from U(0, 10) cm, seed 12345; the hidden test case
 * "[.defaults]" in tests/pi_controller repeats it in about 12 s). It found
 * kp 1.688 V/cm, ki 0.01184 V/(cm*s), u0 0.867 V. Rounded to kp 1.7,
 * ki 0.012, u0 0.85 they score a mean |e| of 0.444 cm per step on the 100
 * fixed evaluation episodes, where the P prior scores 1.858 cm. That is
 * Ti = kp/ki of about 140 s, and u0 near the 0.7-1.6 V that hold the levels
 * of the set-point range; the cost is flat there (kp 1.5-2.2 within 2%).
 */
#include "schema.hpp"

#include "nlopt_algorithms.hpp"
#include "pi_law.hpp"

#include <aidrl/sdk/param_info.hpp>

namespace aidrl::pi_controller {
namespace {

using aidrl::sdk::bool_param;
using aidrl::sdk::int_list_param;
using aidrl::sdk::int_param;
using aidrl::sdk::real_list_param;
using aidrl::sdk::real_param;
using aidrl::sdk::text_param;

// The bound of every gain, offset, search-range end and weight. The law and
// the cost multiply and add these values, so an infinite one would turn
// every output into inf or NaN; the host's range check refuses it with the
// manifest's file and line. 1e12 lies far beyond any useful value (the
// widest search drives kp to about 40 V/cm, and a tracking gain of 1e12 1/s
// holds the output at the bound to 1e-9 V) and refuses only +-inf.
constexpr double kMaxMagnitude = 1e12;

constexpr aidrl_param_info kParams[] = {
    // ---- the law: one loop per input; a single value is every loop's
    real_list_param(
        "kp", "1.7", -kMaxMagnitude, kMaxMagnitude, "input unit per output unit",
        "Proportional gain of each loop, from the error r - y of its output to its input (V/cm "
        "on the double tank); one value per input, or one for every loop. The default is "
        "tuned for the double tank (mean |e| 0.444 cm per step on the evaluation set, P "
        "prior 1.858); tune() replaces it. get_param reads loop k's as kp[k] (kp: loop 0), likewise ki[k], "
        "u0[k]."),
    real_list_param("ki", "0.012", -kMaxMagnitude, kMaxMagnitude, "input unit per (output unit*s)",
                    "Integral gain of each loop: the integral term gains ki*e*Ts per sample; removes the "
                    "steady-state offset of a P law. The default is tuned for the double tank "
                    "(V/(cm*s)) with the other defaults."),
    real_list_param("u0", "0.85", -kMaxMagnitude, kMaxMagnitude, "input unit",
                    "Input offset of each loop: its output at zero error with an empty integrator. With "
                    "integral action it shapes the start of an episode; the default is tuned for the "
                    "double tank, where 0.7-1.6 V hold the levels of the set-point range (the P prior's "
                    "5 V suits a P law only)."),
    int_list_param("pairing", "", 0, 1e6, "",
                   "For each input k, the index of the output whose error drives it (a decentralised "
                   "PI: loop k from output pairing[k] to input k); every output drives exactly one "
                   "input. Empty (the default): output k drives input k."),
    text_param("anti_windup", "conditional",
               "How the integrator is kept from winding up at the plant's input bounds: "
               "conditional stops integrating while the output is beyond a bound and the error "
               "pushes it further; back_calculation feeds tracking_gain*(u_sat - u) back into it.",
               kAntiWindupChoices),
    real_param("tracking_gain", 0.01, 0.0, kMaxMagnitude, "1/s",
               "Back-calculation gain kt: the integral term moves by kt*(u_sat - u) per second. "
               "The default is about 1/Ti = ki/kp of the default gains (the usual Tt = Ti); any "
               "value is stable (implicit discretisation), large ones hold the output at the "
               "bound, 0 is none."),
    bool_param("clamp", false,
               "When true, limit the output to the plant's input bounds; by default the plant "
               "saturates, which leaves room for a residual learner. Anti-windup works either "
               "way."),
    real_list_param("start_input", "0", -kMaxMagnitude, kMaxMagnitude, "input unit",
                    "Optional, per input (or one for all): when set, the first output after a reset is "
                    "this input and the integrator is set to match (a bumpless start); when absent, "
                    "reset() just empties the integrator.",
                    AIDRL_PARAM_FLAG_OPTIONAL),

    // ---- tuning: search box, per loop (the host checks each end, config.cpp their order)
    real_list_param("kp_min", "0", -kMaxMagnitude, kMaxMagnitude, "input unit per output unit",
                    "Lower end of the tuner's search range for kp, per loop (or one for all)."),
    real_list_param("kp_max", "10", -kMaxMagnitude, kMaxMagnitude, "input unit per output unit",
                    "Upper end of the tuner's search range for kp, per loop (or one for all)."),
    real_list_param("ki_min", "0", -kMaxMagnitude, kMaxMagnitude, "input unit per (output unit*s)",
                    "Lower end of the tuner's search range for ki, per loop (or one for all)."),
    real_list_param("ki_max", "0.2", -kMaxMagnitude, kMaxMagnitude, "input unit per (output unit*s)",
                    "Upper end of the tuner's search range for ki, per loop (or one for all)."),
    bool_param("tune_u0", false,
               "When true, the tuner searches u0 too, in [u0_min, u0_max]; otherwise u0 keeps its "
               "manifest value."),
    real_list_param("u0_min", "0", -kMaxMagnitude, kMaxMagnitude, "input unit",
                    "Lower end of the search range for u0 (with tune_u0), per loop (or one for all)."),
    real_list_param("u0_max", "10", -kMaxMagnitude, kMaxMagnitude, "input unit",
                    "Upper end of the search range for u0 (with tune_u0), per loop (or one for all)."),

    // ---- tuning: cost
    real_param("tune_tv_weight", 0.0, 0.0, kMaxMagnitude, "output unit per input unit",
               "Weight of the applied input's total variation per step (summed over inputs; V on "
               "the double tank) added to the mean |e| per step (summed over outputs; cm): raise it "
               "to trade tracking for a calmer input."),
    real_param("tune_overshoot_weight", 0.0, 0.0, kMaxMagnitude, "",
               "Weight of the mean overshoot per episode (past the set point, in the direction of "
               "approach, summed over outputs) added to the mean |e| per step."),

    // ---- tuning: optimiser
    text_param("tune_algorithm", "sbplx",
               "NLopt algorithm: sbplx, neldermead, bobyqa, cobyla search locally from the current "
               "gains; direct, direct_l, crs2, isres search the whole box and are followed by a "
               "local polish.",
               kAlgorithmChoices),
    text_param("tune_polish_algorithm", "sbplx",
               "Local algorithm that refines the best point of a global algorithm, or none.", kPolishChoices),
    int_param("tune_max_evaluations", 300, 1, 1e7, "",
              "Budget of closed-loop evaluations (each runs every tuning episode) for the whole "
              "tuning."),
    real_param("tune_polish_fraction", 0.25, 0.0, 1.0, "",
               "Share of the budget kept for the local polish after a global algorithm."),
    real_param("tune_xtol_rel", 1e-4, 0.0, 1.0, "",
               "Stop when a step changes every tuned gain by less than this fraction of its "
               "value."),
    real_param("tune_ftol_rel", 1e-6, 0.0, 1.0, "",
               "Stop when a step changes the cost by less than this fraction of its value."),
    int_param("tune_log_every", 50, 0, 1e9, "",
              "Log the best gains so far every this many evaluations; 0 logs only the summary."),
};

}  // namespace

constexpr std::array<const aidrl_param_info *, kParamCount> kSchema = aidrl::sdk::schema_of(kParams);

}  // namespace aidrl::pi_controller
