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

#include <cmath>
#include <limits>

namespace aidrl::pi_controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint32_t kSize = sizeof(aidrl_param_info);

constexpr aidrl_param_info real(const char *name, double def, double lo, double hi,
                                const char *unit, const char *doc, uint32_t flags = 0) {
  return {kSize, AIDRL_PARAM_REAL, name, def, nullptr, lo, hi, unit, doc, nullptr, flags, 0};
}
constexpr aidrl_param_info integer(const char *name, double def, double lo, double hi,
                                   const char *doc) {
  return {kSize, AIDRL_PARAM_INT, name, def, nullptr, lo, hi, "", doc, nullptr, 0, 0};
}
constexpr aidrl_param_info boolean(const char *name, bool def, const char *doc) {
  return {kSize, AIDRL_PARAM_BOOL, name, def ? 1.0 : 0.0, nullptr, 0.0, 1.0, "", doc, nullptr, 0, 0};
}
constexpr aidrl_param_info text(const char *name, const char *def, const char *choices,
                                const char *doc) {
  return {kSize, AIDRL_PARAM_STRING, name, 0.0, def, -kInf, kInf, "", doc, choices, 0, 0};
}

// ---- the law
constexpr aidrl_param_info kKp =
    real("kp", 1.7, -kInf, kInf, "V/cm",
         "Proportional gain from level error (r - y) to pump voltage. The default is tuned for the "
         "double tank (mean |e| 0.444 cm per step on the evaluation set, P prior 1.858); tune() "
         "replaces it.");
constexpr aidrl_param_info kKi = real(
    "ki", 0.012, -kInf, kInf, "V/(cm*s)",
    "Integral gain: the integral term gains ki*e*Ts per sample; removes the steady-state offset "
    "of a P law. The default is tuned for the double tank with the other defaults.");
constexpr aidrl_param_info kU0 = real(
    "u0", 0.85, -kInf, kInf, "V",
    "Input offset: the output at zero error with an empty integrator. With integral action it "
    "shapes the start of an episode; the default is tuned for the double tank, where 0.7-1.6 V "
    "hold the levels of the set-point range (the P prior's 5 V suits a P law only).");
constexpr aidrl_param_info kAntiWindup = text(
    "anti_windup", "conditional", "conditional|back_calculation|none",
    "How the integrator is kept from winding up at the plant's input bounds: conditional stops "
    "integrating while the output is beyond a bound and the error pushes it further; "
    "back_calculation feeds tracking_gain*(u_sat - u) back into it.");
constexpr aidrl_param_info kTrackingGain =
    real("tracking_gain", 0.01, 0.0, kInf, "1/s",
         "Back-calculation gain kt: the integral term moves by kt*(u_sat - u) per second. The "
         "default is about 1/Ti = ki/kp of the default gains (the usual Tt = Ti); any value is "
         "stable (implicit discretisation), large ones hold the output at the bound, 0 is none.");
constexpr aidrl_param_info kClamp = boolean(
    "clamp", false,
    "When true, limit the output to the plant's input bounds; by default the plant saturates, "
    "which leaves room for a residual learner. Anti-windup works either way.");
constexpr aidrl_param_info kStartInput = real(
    "start_input", 0.0, -kInf, kInf, "V",
    "Optional: when set, the first output after a reset is this input and the integrator is set "
    "to match (a bumpless start); when absent, reset() just empties the integrator.",
    AIDRL_PARAM_FLAG_OPTIONAL);

// ---- tuning: search box
constexpr aidrl_param_info kKpMin =
    real("kp_min", 0.0, -kInf, kInf, "V/cm", "Lower end of the tuner's search range for kp.");
constexpr aidrl_param_info kKpMax =
    real("kp_max", 10.0, -kInf, kInf, "V/cm", "Upper end of the tuner's search range for kp.");
constexpr aidrl_param_info kKiMin =
    real("ki_min", 0.0, -kInf, kInf, "V/(cm*s)", "Lower end of the tuner's search range for ki.");
constexpr aidrl_param_info kKiMax =
    real("ki_max", 0.2, -kInf, kInf, "V/(cm*s)", "Upper end of the tuner's search range for ki.");
constexpr aidrl_param_info kTuneU0 =
    boolean("tune_u0", false,
            "When true, the tuner searches u0 too, in [u0_min, u0_max]; otherwise u0 "
            "keeps its manifest value.");
constexpr aidrl_param_info kU0Min =
    real("u0_min", 0.0, -kInf, kInf, "V", "Lower end of the search range for u0 (with tune_u0).");
constexpr aidrl_param_info kU0Max =
    real("u0_max", 10.0, -kInf, kInf, "V", "Upper end of the search range for u0 (with tune_u0).");

// ---- tuning: cost
constexpr aidrl_param_info kTvWeight = real(
    "tune_tv_weight", 0.0, 0.0, kInf, "cm/V",
    "Weight of the applied input's total variation per step (V) added to the mean |e| per step "
    "(cm): raise it to trade tracking for a calmer pump.");
constexpr aidrl_param_info kOvershootWeight =
    real("tune_overshoot_weight", 0.0, 0.0, kInf, "",
         "Weight of the mean overshoot per episode (cm past the set point, in the direction of "
         "approach) added to the mean |e| per step (cm).");

// ---- tuning: optimiser
constexpr aidrl_param_info kAlgorithm = text(
    "tune_algorithm", "sbplx", kAlgorithmChoices,
    "NLopt algorithm: sbplx, neldermead, bobyqa, cobyla search locally from the current gains; "
    "direct, direct_l, crs2, isres search the whole box and are followed by a local polish.");
constexpr aidrl_param_info kPolish =
    text("tune_polish_algorithm", "sbplx", kPolishChoices,
         "Local algorithm that refines the best point of a global algorithm, or none.");
constexpr aidrl_param_info kMaxEvaluations = integer(
    "tune_max_evaluations", 300, 1, 1e7,
    "Budget of closed-loop evaluations (each runs every tuning episode) for the whole tuning.");
constexpr aidrl_param_info kPolishFraction =
    real("tune_polish_fraction", 0.25, 0.0, 1.0, "",
         "Share of the budget kept for the local polish after a global algorithm.");
constexpr aidrl_param_info kXtolRel =
    real("tune_xtol_rel", 1e-4, 0.0, 1.0, "",
         "Stop when a step changes every tuned gain by less than this fraction of its value.");
constexpr aidrl_param_info kFtolRel =
    real("tune_ftol_rel", 1e-6, 0.0, 1.0, "",
         "Stop when a step changes the cost by less than this fraction of its value.");
constexpr aidrl_param_info kLogEvery =
    integer("tune_log_every", 50, 0, 1e9,
            "Log the best gains so far every this many evaluations; 0 logs only the summary.");

const aidrl_param_info *const kSchema[] = {
    &kKp,
    &kKi,
    &kU0,
    &kAntiWindup,
    &kTrackingGain,
    &kClamp,
    &kStartInput,
    &kKpMin,
    &kKpMax,
    &kKiMin,
    &kKiMax,
    &kTuneU0,
    &kU0Min,
    &kU0Max,
    &kTvWeight,
    &kOvershootWeight,
    &kAlgorithm,
    &kPolish,
    &kMaxEvaluations,
    &kPolishFraction,
    &kXtolRel,
    &kFtolRel,
    &kLogEvery,
};

}  // namespace

const aidrl_param_info *const *schema() noexcept { return kSchema; }

std::uint32_t schema_size() noexcept {
  return static_cast<std::uint32_t>(sizeof kSchema / sizeof kSchema[0]);
}

}  // namespace aidrl::pi_controller
