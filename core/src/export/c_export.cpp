/// @file c_export.cpp
/// write_c_export(): the ControllerModel as <name>.h and <name>.c, plain C
/// that compiles under C99 and C89 with -Wall -Wextra -pedantic -Werror and
/// mirrors ControllerModelRunner::step line by line (controller_model.hpp).
/// The network runs in float (double for a double-precision learner); the
/// prior, the scaling and the controller's memory in <NAME>_REAL, double by
/// default, because float integrators drift away from the runner as a run
/// goes on (tests/export/test_c_export.cpp measures both).
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace aidrl {

namespace {

// ------------------------------------------------------------ text pieces

std::string upper(const std::string &s) {
  std::string out = s;
  for (char &c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return out;
}

// A value as a C floating literal that reads back to the same double.
std::string real_literal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// A value rounded to float, as a float literal that reads back exactly.
std::string float_literal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(v)));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

// Text put inside a C comment: nothing that ends or nests the comment, no
// trigraph, no control character.
std::string comment_safe(const std::string &text) {
  std::string out;
  for (char c : text) {
    const bool breaks = !out.empty() && ((out.back() == '*' && c == '/') || (out.back() == '/' && c == '*') ||
                                         (out.back() == '?' && c == '?'));
    if (breaks) out += ' ';
    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
  }
  return out;
}

// The precision the policy runs in: its C type, literals and tanh.
struct NetType {
  std::string type;
  bool single;
  std::string literal(double v) const { return single ? float_literal(v) : real_literal(v); }
};

NetType net_type(const ControllerModel &m) {
  const bool single = !m.policy || m.policy->float32;
  return {single ? "float" : "double", single};
}

// A static const array, a few values per line.
template <class Format>
std::string c_array(const std::string &type, const std::string &name, const std::vector<double> &values,
                    Format format, const std::string &comment) {
  std::string out = "/* " + comment_safe(comment) + " */\nstatic const " + type + " " + name + "[" +
                    std::to_string(values.size()) + "] = {";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += (i % 6 == 0) ? "\n  " : " ";
    out += format(values[i]);
    if (i + 1 < values.size()) out += ",";
  }
  return out + "\n};\n";
}

std::string real_array(const std::string &n, const std::string &name, const std::vector<double> &v,
                       const std::string &comment) {
  return c_array(upper(n) + "_REAL", name, v, real_literal, comment);
}

std::string unsigned_array(const std::string &name, const std::vector<uint32_t> &v,
                           const std::string &comment) {
  std::vector<double> d(v.begin(), v.end());
  return c_array(
      "unsigned", name, d, [](double x) { return std::to_string(static_cast<uint32_t>(x)) + "u"; }, comment);
}

// ------------------------------------------------------------ model checks

[[noreturn]] void refuse(const std::string &what) {
  throw Error("cannot export the controller to C: " + what);
}

void check_finite(const std::vector<double> &values, const std::string &what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      refuse(what + "[" + std::to_string(i) + "] is " + std::to_string(values[i]) +
             "; every number must be finite");
}

void check_size(std::size_t got, std::size_t want, const std::string &what) {
  if (got != want)
    refuse(what + " has " + std::to_string(got) + " entries, the model needs " + std::to_string(want) +
           " (a ControllerModel that describe_controller() did not build?)");
}

void check_prior(const ControllerModel &m) {
  const PriorLaw &law = *m.prior;
  const std::size_t nu = m.n_input();
  check_size(law.pairing.size(), nu, "the prior's pairing");
  // The law's bounds are written (and must be finite) only when the
  // anti-windup or the clamp uses them; a P law without clamp has +-inf.
  const bool bounds_used = law.anti_windup != AntiWindupScheme::None || law.clamp;
  const std::pair<const std::vector<double> *, const char *> parts[] = {
      {&law.kp, "kp"}, {&law.ki, "ki"}, {&law.u0, "u0"}, {&law.u_min, "u_min"}, {&law.u_max, "u_max"}};
  for (const auto &[values, what] : parts) {
    check_size(values->size(), nu, std::string("the prior's ") + what);
    if (bounds_used || (values != &law.u_min && values != &law.u_max))
      check_finite(*values, std::string("the prior's ") + what);
  }
  if (law.start_input) {
    check_size(law.start_input->size(), nu, "the prior's start_input");
    check_finite(*law.start_input, "the prior's start_input");
  }
  for (uint32_t j : law.pairing)
    if (j >= m.n_output())
      refuse("the prior pairs an input with output " + std::to_string(j) + " of " +
             std::to_string(m.n_output()));
  check_finite({law.tracking_gain, law.sample_time_s}, "the prior's tracking_gain, sample_time_s");
}

void check_policy(const ControllerModel &m) {
  const auto &layers = m.policy->layers;
  if (layers.empty()) refuse("the policy has no layer");
  uint32_t n_in = m.n_obs();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const DenseLayerModel &layer = layers[l];
    const std::string what = "policy layer " + std::to_string(l);
    check_size(layer.n_in, n_in, what + "'s input");
    check_size(layer.weights.size(), std::size_t{layer.n_in} * layer.n_out, what + "'s weights");
    check_size(layer.bias.size(), layer.n_out, what + "'s bias");
    check_finite(layer.weights, what + "'s weights");
    check_finite(layer.bias, what + "'s bias");
    n_in = layer.n_out;
  }
  check_size(n_in, m.n_input(), "the policy's output");
  check_size(m.action_scale.size(), m.n_input(), "action_scale");
  check_finite(m.action_scale, "action_scale");
  for (const ObservationEntry &o : m.observation) {
    const uint32_t n = o.kind == ObservationEntry::Kind::State ? m.n_state() : m.n_output();
    if (o.of >= n)
      refuse("an observation entry refers to signal " + std::to_string(o.of) + " of " + std::to_string(n));
    if (o.kind == ObservationEntry::Kind::IntegralError ? o.scale == 0.0 : o.hi == o.lo)
      refuse("an observation entry of signal " + std::to_string(o.of) +
             " has an empty range (scale 0 or lo = hi)");
  }
}

void check_model(const ControllerModel &m, const std::string &name) {
  const std::string problem = export_name_problem(name);
  if (!problem.empty()) refuse("the export name '" + name + "' " + problem);
  if (m.n_input() == 0 || m.n_output() == 0) refuse("the plant has no input or no output");
  if (!(m.sample_time_s > 0.0) || !std::isfinite(m.sample_time_s)) refuse("the sample time must be positive");
  std::vector<double> bounds;
  for (const SignalModel &s : m.inputs) bounds.insert(bounds.end(), {s.min, s.max});
  check_finite(bounds, "the input bounds");
  if (m.prior) check_prior(m);
  if (!m.prior) check_size(m.action_offset.size(), m.n_input(), "action_offset");
  if (!m.prior) check_finite(m.action_offset, "action_offset");
  if (m.policy) check_policy(m);
}

// ------------------------------------------------------------ metadata

std::string signal_line(const std::string &key, const SignalModel &s) {
  return key + ": " + s.name + " [" + s.unit + "] " + real_literal(s.min) + " to " + real_literal(s.max) +
         "\n";
}

// The provenance, one "key: value" per line (control characters blanked).
std::string metadata_text(const ControllerModel &m, const std::string &name) {
  const ControllerProvenance &p = m.provenance;
  auto none = [](const std::string &s) { return s.empty() ? std::string("none") : s; };
  std::string t = "format: aidrl c export 1\nname: " + name + "\naidrl_version: " + p.aidrl_version +
                  "\nmanifest: " + p.manifest_path + "\nmanifest_hash: " + p.manifest_hash +
                  "\nplant: " + p.plant_plugin + "\nprior: " + none(p.prior_plugin) +
                  "\nlearner: " + none(p.learner_plugin) + "\ncheckpoint: " + none(p.checkpoint) +
                  "\ntrained_steps: " + std::to_string(p.trained_steps) +
                  "\nsample_time_s: " + real_literal(m.sample_time_s) + "\n";
  for (std::size_t i = 0; i < m.states.size(); ++i)
    t += signal_line("state_" + std::to_string(i), m.states[i]);
  for (std::size_t i = 0; i < m.outputs.size(); ++i)
    t += signal_line("output_" + std::to_string(i), m.outputs[i]);
  for (std::size_t i = 0; i < m.inputs.size(); ++i)
    t += signal_line("input_" + std::to_string(i), m.inputs[i]);
  std::string clean;
  for (char c : t) clean += (c == '\n' || static_cast<unsigned char>(c) >= 0x20) && c != 0x7f ? c : ' ';
  return clean;
}

// The metadata as a char array: C89 guarantees string literals of 509
// characters only, and every byte as a character constant keeps any text.
std::string c_metadata(const ControllerModel &m, const std::string &n) {
  const std::string text = metadata_text(m, n);
  std::string out = "/* The provenance text " + n +
                    "_metadata() returns, one \"key: value\" per line. */\n"
                    "static const char " +
                    n + "_metadata_text[" + std::to_string(text.size() + 1) + "] = {";
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const unsigned char c = i < text.size() ? static_cast<unsigned char>(text[i]) : 0;
    char code[12];
    if (c >= 0x20 && c < 0x7f && c != '\'' && c != '\\')
      std::snprintf(code, sizeof code, "'%c'", c);
    else
      std::snprintf(code, sizeof code, "'\\%03o'", c);
    out += (i % 12 == 0) ? "\n  " : " ";
    out += code;
    if (i < text.size()) out += ",";
  }
  return out + "\n};\n";
}

// ------------------------------------------------------------ the header

std::string signal_doc(const std::string &arg, const SignalModel &s, const std::string &role) {
  return " *   " + arg + "  " + comment_safe(s.name) + ": " + role + ", " +
         comment_safe(s.unit.empty() ? "no unit" : s.unit) + ", " + real_literal(s.min) + " to " +
         real_literal(s.max) + "\n";
}

std::string header_signals(const ControllerModel &m) {
  std::string t = " * Signals, in the plant's units:\n";
  for (std::size_t i = 0; i < m.states.size(); ++i)
    t += signal_doc("x[" + std::to_string(i) + "]", m.states[i], "measured state, nominal range");
  for (std::size_t i = 0; i < m.outputs.size(); ++i)
    t += signal_doc("y[" + std::to_string(i) + "]", m.outputs[i], "measured output, nominal range");
  for (std::size_t i = 0; i < m.outputs.size(); ++i)
    t +=
        signal_doc("r[" + std::to_string(i) + "]", m.outputs[i], "set point of y[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < m.inputs.size(); ++i)
    t += signal_doc("u[" + std::to_string(i) + "]", m.inputs[i], "input asked for, bounds");
  return t + " *   u is not limited to its bounds" +
         (m.prior && m.prior->clamp ? " beyond the prior's clamp" : "") +
         ": the plant (or its driver) saturates it.\n";
}

std::size_t weight_count(const ControllerModel &m) {
  std::size_t n = 0;
  if (m.policy)
    for (const DenseLayerModel &l : m.policy->layers) n += l.weights.size() + l.bias.size();
  return n;
}

std::size_t widest_hidden(const ControllerModel &m) {
  std::size_t w = 0;
  if (m.policy)
    for (std::size_t l = 0; l + 1 < m.policy->layers.size(); ++l)
      w = std::max<std::size_t>(w, m.policy->layers[l].n_out);
  return w;
}

std::string header_memory(const ControllerModel &m, const std::string &n) {
  const std::string N = upper(n), net = net_type(m).type;
  const std::size_t net_bytes = net == "float" ? 4 : 8;
  const std::size_t hidden = widest_hidden(m), layers = m.policy ? m.policy->layers.size() : 0;
  const std::size_t buffers = layers >= 3 ? 2 : (layers == 2 ? 1 : 0);
  std::string t =
      " * Arithmetic and memory:\n"
      " *   " +
      (m.policy ? "The policy network runs in " + net + "; its " + std::to_string(weight_count(m)) +
                      " weights and biases are static const " + net +
                      " arrays: " + std::to_string(weight_count(m) * net_bytes) + " bytes of flash.\n"
                : "No policy: u is the prior's (or the fixed offset) alone.\n") +
      " *   The prior, the scaling and the memory (integrated error z, integral\n"
      " *   terms q) use " +
      N +
      "_REAL, double by default: float integrators drift\n"
      " *   from the reference more with every step (an integral term stops changing\n"
      " *   once its increment is below its rounding). An MCU without a\n"
      " *   double FPU pays a few soft-float operations per step; define " +
      N +
      "_REAL\n"
      " *   as float (for this header and " +
      n +
      ".c alike) to avoid them.\n"
      " *   All memory is in " +
      n + "_state (" + n +
      "_state_size() bytes): no heap, no\n"
      " *   static that changes, nothing beyond <math.h> (link with -lm).\n"
      " *   Stack: " +
      n + "_step keeps " + std::to_string(buffers) + " array(s) of " + std::to_string(hidden) + " " + net +
      " (hidden layers), " + std::to_string(m.n_obs()) + " " + net + " (observation) and\n" + " *   " +
      std::to_string(m.n_input()) + " " + N + "_REAL on the stack, about " +
      std::to_string((buffers * hidden + m.n_obs() + m.n_input()) * net_bytes + m.n_input() * 8) +
      " bytes plus a few scalars.\n";
  return t;
}

std::string header_comment(const ControllerModel &m, const std::string &n) {
  const ControllerProvenance &p = m.provenance;
  const std::string N = upper(n);
  return "/* " + n + ".h: a set-point controller exported by aidrl " + comment_safe(p.aidrl_version) +
         " (aidrl export --format c).\n *\n * Provenance (" + n + "_metadata() returns it as text):\n" +
         " *   manifest " + comment_safe(p.manifest_path) + " (hash " + comment_safe(p.manifest_hash) +
         ")\n" + " *   plant " + comment_safe(p.plant_plugin) + ", prior " +
         comment_safe(p.prior_plugin.empty() ? "none" : p.prior_plugin) + ", learner " +
         comment_safe(p.learner_plugin.empty() ? "none" : p.learner_plugin) + "\n *   checkpoint " +
         comment_safe(p.checkpoint.empty() ? "none" : p.checkpoint) + ", trained on " +
         std::to_string(p.trained_steps) + " samples\n *\n" + header_signals(m) + " *\n * Sample time: " + N +
         "_SAMPLE_TIME_S = " + real_literal(m.sample_time_s) + " s; call " + n +
         "_step once per sample.\n *\n * Call order:\n *   " + n + "_state s;\n *   " + n +
         "_init(&s);                       once\n *   every sample: measure x and y, " + n +
         "_step(&s, x, y, r, u), apply u\n *   " + n +
         "_reset(&s);                      before a new episode, after a pause\n *\n" + header_memory(m, n) +
         " */\n";
}

std::string header_text(const ControllerModel &m, const std::string &n) {
  const std::string N = upper(n);
  return header_comment(m, n) + "#ifndef " + N + "_H\n#define " + N +
         "_H\n\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n#define " + N + "_N_STATE " +
         std::to_string(m.n_state()) + "\n#define " + N + "_N_OUTPUT " + std::to_string(m.n_output()) +
         "\n#define " + N + "_N_INPUT " + std::to_string(m.n_input()) + "\n#define " + N + "_N_OBS " +
         std::to_string(m.n_obs()) + "\n#define " + N + "_SAMPLE_TIME_S " + real_literal(m.sample_time_s) +
         "\n\n#ifndef " + N + "_REAL\n#define " + N +
         "_REAL double\n#endif\n\n"
         "/* The controller's memory; the caller owns it, " +
         n +
         "_reset() clears it. */\n"
         "typedef struct " +
         n + "_state {\n  " + N + "_REAL z[" + N +
         "_N_OUTPUT];         /* integrated error r - y (output unit * s) */\n  " + N + "_REAL q[" + N +
         "_N_INPUT];          /* the prior's integral terms (input unit) */\n  " + N + "_REAL u_clamped[" +
         N +
         "_N_INPUT];  /* last u, clamped to its bounds */\n  int started;                   /* 0 until the "
         "first step after reset */\n} " +
         n +
         "_state;\n\n"
         "void " +
         n + "_init(" + n + "_state *s);\nvoid " + n + "_reset(" + n +
         "_state *s);\n"
         "void " +
         n + "_step(" + n +
         "_state *s, const float x[], const float y[], const float r[], float u[]);\n"
         "unsigned long " +
         n + "_state_size(void);\nvoid " + n +
         "_dimensions(unsigned *nx, unsigned *ny, unsigned *nu);\nconst char *" + n +
         "_metadata(void);\n\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* " + N + "_H */\n";
}

// ------------------------------------------------------------ the C file

// A float network's tanh: the rational approximation the learners' own
// kernels use (Eigen 3.4's generic_fast_tanh_float, coefficient for
// coefficient), so the export computes what the learner computed, and a
// step costs a few multiplies per unit instead of a libm call (tanhf was
// two thirds of a [128,128,128] step). C89: no fabsf, no tanhf needed.
std::string c_fast_tanh(const std::string &n) {
  const std::string N = upper(n);
  return "/* tanh in float: Eigen 3.4's rational approximation, as the learner's kernels use it. */\n"
         "static float " +
         n +
         "_tanh(float a)\n{\n"
         "  const float x = a > 7.99881172180175781f ? 7.99881172180175781f\n"
         "                : (a < -7.99881172180175781f ? -7.99881172180175781f : a);\n"
         "  const float x2 = x * x;\n  float p, q;\n"
         "  p = x2 * -2.76076847742355e-16f + 2.00018790482477e-13f;\n"
         "  p = x2 * p + -8.60467152213735e-11f;\n  p = x2 * p + 5.12229709037114e-08f;\n"
         "  p = x2 * p + 1.48572235717979e-05f;\n  p = x2 * p + 6.37261928875436e-04f;\n"
         "  p = x2 * p + 4.89352455891786e-03f;\n  p = x * p;\n"
         "  q = x2 * 1.19825839466702e-06f + 1.18534705686654e-04f;\n"
         "  q = x2 * q + 2.26843463243900e-03f;\n  q = x2 * q + 4.89352518554385e-03f;\n"
         "  /* A select, not a branch, so the activation loop vectorises. */\n"
         "  return (a < 0 ? -a : a) < 0.0004f ? a : p / q;\n}\n#define " +
         N + "_TANH(v) " + n + "_tanh(v)\n\n";
}

std::string c_prelude(const ControllerModel &m, const std::string &n) {
  const std::string N = upper(n);
  std::string t = "/* " + n + ".c: the controller of " + n +
                  ".h (generated by aidrl export; do not edit). */\n#include \"" + n +
                  ".h\"\n\n#include <math.h>\n\n";
  if (!m.policy) return t;
  if (net_type(m).single)
    t += c_fast_tanh(n);
  else
    t += "#define " + N + "_TANH(v) tanh(v)\n\n";
  return t;
}

std::string c_constants(const ControllerModel &m, const std::string &n) {
  std::vector<double> lo, hi;
  for (const SignalModel &s : m.inputs) {
    lo.push_back(s.min);
    hi.push_back(s.max);
  }
  std::string t =
      real_array(n, n + "_u_min", lo, "input bounds: the clamped u of the integrated error's anti-windup") +
      real_array(n, n + "_u_max", hi, "");
  if (!m.prior) t += real_array(n, n + "_action_offset", m.action_offset, "u without a prior");
  if (m.policy) t += real_array(n, n + "_action_scale", m.action_scale, "input units per unit of action");
  return t + "\n";
}

std::string c_law_constants(const PriorLaw &law, const std::string &n) {
  const std::string N = upper(n);
  std::string t =
      unsigned_array(n + "_pairing", law.pairing, "the prior: output whose error drives input k") +
      real_array(n, n + "_kp", law.kp, "proportional gains (input unit per output unit)") +
      real_array(n, n + "_ki", law.ki, "integral gains (per second)") +
      real_array(n, n + "_u0", law.u0, "input at zero error");
  // C compilers warn about an unused static const: the bounds only when used.
  if (law.anti_windup != AntiWindupScheme::None || law.clamp)
    t += real_array(n, n + "_law_min", law.u_min, "bounds of the anti-windup and the clamp") +
         real_array(n, n + "_law_max", law.u_max, "");
  if (law.start_input) t += real_array(n, n + "_start_input", *law.start_input, "the bumpless first input");
  t += "#define " + N + "_LAW_TS ((" + N + "_REAL)" + real_literal(law.sample_time_s) + ")\n";
  if (law.anti_windup == AntiWindupScheme::BackCalculation)
    t += "#define " + N + "_TRACKING_GAIN ((" + N + "_REAL)" + real_literal(law.tracking_gain) + ")\n";
  return t + "\n";
}

std::string c_weights(const ControllerModel &m, const std::string &n) {
  const NetType net = net_type(m);
  const char *names[] = {"identity", "tanh", "relu"};
  std::string t;
  for (std::size_t l = 0; l < m.policy->layers.size(); ++l) {
    const DenseLayerModel &layer = m.policy->layers[l];
    const std::string id = std::to_string(l);
    const std::string what = "layer " + id + ": " + std::to_string(layer.n_in) + " -> " +
                             std::to_string(layer.n_out) + ", " + names[static_cast<int>(layer.activation)];
    auto lit = [&](double v) { return net.literal(v); };
    // Stored input-major (the transpose of W), so that _dense adds one
    // column per input to every output: a loop over contiguous outputs
    // that compilers vectorise without reassociating any sum.
    std::vector<double> transposed(layer.weights.size());
    for (uint32_t o = 0; o < layer.n_out; ++o)
      for (uint32_t i = 0; i < layer.n_in; ++i)
        transposed[std::size_t{i} * layer.n_out + o] = layer.weights[std::size_t{o} * layer.n_in + i];
    t += c_array(net.type, n + "_w" + id, transposed, lit,
                 what + "; weights transposed: w[i * n_out + o] = W[o][i]");
    t += c_array(net.type, n + "_b" + id, layer.bias, lit, "layer " + id + ": bias");
  }
  return t + "\n";
}

std::string c_observation_tables(const ControllerModel &m, const std::string &n) {
  std::vector<uint32_t> kind, of;
  std::vector<double> lo, span, scale, clip;
  for (const ObservationEntry &o : m.observation) {
    kind.push_back(static_cast<uint32_t>(o.kind));
    of.push_back(o.of);
    lo.push_back(o.lo);
    span.push_back(o.hi - o.lo);
    scale.push_back(o.scale);
    clip.push_back(o.clip);
  }
  return unsigned_array(n + "_obs_kind", kind, "observation: 0 state, 1 set point, 2 integrated error") +
         unsigned_array(n + "_obs_of", of, "the state or output index") +
         real_array(n, n + "_obs_lo", lo, "x and r mapped from [lo, lo + span] onto [-1, 1]") +
         real_array(n, n + "_obs_span", span, "") +
         real_array(n, n + "_obs_scale", scale, "z observed as z / scale") +
         real_array(n, n + "_obs_clip", clip, "... clipped to +-clip (0: no clip)") + "\n";
}

std::string c_dense(const ControllerModel &m, const std::string &n) {
  const std::string T = net_type(m).type, N = upper(n);
  // Each out[o] sums b[o], then w[i][o] * in[i] for i = 0, 1, ...: the
  // order of a row-by-row dot product, so the result is the same.
  return "/* One dense layer: out = activation(W * in + b); 1 tanh, 2 relu, 0 identity.\n"
         " * w is W transposed (w[i * n_out + o] = W[o][i]). */\n"
         "static void " +
         n + "_dense(const " + T + " w[], const " + T +
         " b[], unsigned n_in, unsigned n_out, int activation,\n"
         "                    const " +
         T + " in[], " + T +
         " out[])\n{\n  unsigned o, i;\n"
         "  for (o = 0; o < n_out; ++o) out[o] = b[o];\n"
         "  for (i = 0; i < n_in; ++i) {\n    const " +
         T + " a = in[i];\n    const " + T +
         " *col = w + i * n_out;\n    for (o = 0; o < n_out; ++o) out[o] += col[o] * a;\n  }\n"
         "  for (o = 0; o < n_out; ++o) {\n"
         "    if (activation == 1) out[o] = " +
         N + "_TANH(out[o]);\n    if (activation == 2 && !(out[o] > 0)) out[o] = 0;\n  }\n}\n\n";
}

std::string c_policy(const ControllerModel &m, const std::string &n) {
  const std::string T = net_type(m).type;
  const auto &layers = m.policy->layers;
  const std::string width = std::to_string(widest_hidden(m));
  std::string t = "/* The policy's deterministic action from the observation. */\nstatic void " + n +
                  "_policy(const " + T + " obs[], " + T + " act[])\n{\n";
  if (layers.size() >= 2) t += "  " + T + " h0[" + width + "];\n";
  if (layers.size() >= 3) t += "  " + T + " h1[" + width + "];\n";
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const std::string in = l == 0 ? "obs" : "h" + std::to_string((l - 1) % 2);
    const std::string out = l + 1 == layers.size() ? "act" : "h" + std::to_string(l % 2);
    t += "  " + n + "_dense(" + n + "_w" + std::to_string(l) + ", " + n + "_b" + std::to_string(l) + ", " +
         std::to_string(layers[l].n_in) + "u, " + std::to_string(layers[l].n_out) + "u, " +
         std::to_string(static_cast<int>(layers[l].activation)) + ", " + in + ", " + out + ");\n";
  }
  return t + "}\n\n";
}

std::string c_observe(const ControllerModel &m, const std::string &n) {
  const std::string T = net_type(m).type, N = upper(n), R = N + "_REAL";
  return "/* The learner's observation (controller_model.hpp, step 2). */\nstatic void " + n +
         "_observe(const " + n + "_state *s, const float x[], const float r[], " + T +
         " obs[])\n{\n  unsigned i;\n"
         "  for (i = 0; i < " +
         N + "_N_OBS; ++i) {\n    const unsigned of = " + n + "_obs_of[i];\n    " + R + " v;\n    if (" + n +
         "_obs_kind[i] == 2u) {\n      const " + R + " c = " + n + "_obs_clip[i];\n" +
         "      v = s->z[of] / " + n +
         "_obs_scale[i];\n      if (c > 0) v = v < -c ? -c : (c < v ? c : v);\n"
         "    } else {\n      v = (" +
         R + ")(" + n + "_obs_kind[i] == 0u ? x[of] : r[of]);\n      v = 2 * (v - " + n + "_obs_lo[i]) / " +
         n + "_obs_span[i] - 1;\n    }\n    obs[i] = (" + T + ")v;\n  }\n}\n\n";
}

std::string c_integrate(const ControllerModel &m, const std::string &n) {
  const std::string N = upper(n), R = N + "_REAL";
  std::string t =
      "/* The integrated error (step 1), held while u sat at a bound the error pushes it into. */\n"
      "static void " +
      n + "_integrate(" + n +
      "_state *s, const float y[], const float r[])\n{\n"
      "  unsigned j;\n  for (j = 0; j < " +
      N + "_N_OUTPUT; ++j) {\n    const " + R + " e = (" + R + ")r[j] - (" + R + ")y[j];\n";
  if (m.n_input() == m.n_output())
    t += "    if ((s->u_clamped[j] >= " + n + "_u_max[j] && e > 0) || (s->u_clamped[j] <= " + n +
         "_u_min[j] && e < 0)) continue;\n";
  return t + "    s->z[j] += e * (" + R + ")" + N + "_SAMPLE_TIME_S;\n  }\n}\n\n";
}

std::string c_windup(AntiWindupScheme scheme, const std::string &n) {
  const std::string R = upper(n) + "_REAL";
  switch (scheme) {
    case AntiWindupScheme::None: return "  *q += dq;\n  return w;\n";
    case AntiWindupScheme::Conditional:
      return "  if ((w > " + n + "_law_max[k] && dq > 0) || (w < " + n +
             "_law_min[k] && dq < 0))\n"
             "    return p + *q + " +
             n + "_u0[k];\n  *q += dq;\n  return w;\n";
    case AntiWindupScheme::BackCalculation:
      return "  if (w >= " + n + "_law_min[k] && w <= " + n +
             "_law_max[k]) {\n    *q += dq;\n    return w;\n  }\n"
             "  {\n    const " +
             R + " a = " + upper(n) + "_TRACKING_GAIN * " + upper(n) + "_LAW_TS;\n    const " + R +
             " bound = w > " + n + "_law_max[k] ? " + n + "_law_max[k] : " + n + "_law_min[k];\n    const " +
             R + " v = (w + a * bound) / (1 + a);\n    *q = v - p - " + n + "_u0[k];\n    return v;\n  }\n";
  }
  return "";
}

std::string c_pi_loop(const PriorLaw &law, const std::string &n) {
  const std::string N = upper(n), R = N + "_REAL";
  const char *scheme[] = {"none", "conditional", "back-calculation"};
  return "/* One PI loop (plugin.h, AIDRL_LAW_PI_LOOPS), anti-windup: " +
         std::string(scheme[static_cast<int>(law.anti_windup)]) + "; q is its integral term. */\nstatic " +
         R + " " + n + "_pi_loop(unsigned k, " + R + " e, " + R + " *q)\n{\n  const " + R + " p = " + n +
         "_kp[k] * e;\n  " + R + " dq, w;\n  if (" + n + "_ki[k] == 0) return p + *q + " + n +
         "_u0[k];\n  dq = " + n + "_ki[k] * " + N + "_LAW_TS * e;\n  w = p + *q + dq + " + n + "_u0[k];\n" +
         c_windup(law.anti_windup, n) + "}\n\n";
}

std::string c_prior(const PriorLaw &law, const std::string &n) {
  const std::string N = upper(n), R = N + "_REAL";
  std::string t = "/* The prior's input (step 3). */\nstatic void " + n + "_prior(" + n +
                  "_state *s, const float y[], const float r[], " + R + " v[])\n{\n  unsigned k;\n" +
                  "  for (k = 0; k < " + N + "_N_INPUT; ++k) {\n    const unsigned j = " + n +
                  "_pairing[k];\n" + "    const " + R + " e = (" + R + ")r[j] - (" + R + ")y[j];\n    " + R +
                  " w;\n";
  if (law.start_input)
    t += "    if (!s->started) {\n      w = " + n + "_start_input[k];\n      s->q[k] = w - " + n +
         "_kp[k] * e - " + n + "_u0[k];\n    } else {\n      w = " + n + "_pi_loop(k, e, &s->q[k]);\n    }\n";
  else
    t += "    w = " + n + "_pi_loop(k, e, &s->q[k]);\n";
  if (law.clamp)
    t += "    v[k] = w < " + n + "_law_min[k] ? " + n + "_law_min[k] : (" + n + "_law_max[k] < w ? " + n +
         "_law_max[k] : w);\n";
  else
    t += "    v[k] = w;\n";
  return t + "  }\n}\n\n";
}

std::string c_step(const ControllerModel &m, const std::string &n) {
  const std::string N = upper(n), R = N + "_REAL", T = net_type(m).type;
  std::string t = "void " + n + "_step(" + n +
                  "_state *s, const float x[], const float y[], const float r[], float u[])\n{\n  " + R +
                  " v[" + N + "_N_INPUT];\n";
  if (m.policy) t += "  " + T + " obs[" + N + "_N_OBS];\n  " + T + " act[" + N + "_N_INPUT];\n";
  t += "  unsigned k;\n  (void)x;\n  (void)y;\n  (void)r;\n";
  if (m.integral_error) t += "  if (s->started) " + n + "_integrate(s, y, r);\n";
  if (m.policy) t += "  " + n + "_observe(s, x, r, obs);\n";
  if (m.prior)
    t += "  " + n + "_prior(s, y, r, v);\n";
  else
    t += "  for (k = 0; k < " + N + "_N_INPUT; ++k) v[k] = " + n + "_action_offset[k];\n";
  if (m.policy)
    t += "  " + n + "_policy(obs, act);\n  for (k = 0; k < " + N + "_N_INPUT; ++k) v[k] += " + n +
         "_action_scale[k] * (" + R + ")act[k];\n";
  t += "  for (k = 0; k < " + N + "_N_INPUT; ++k) {\n    s->u_clamped[k] = v[k] < " + n + "_u_min[k] ? " + n +
       "_u_min[k] : (" + n + "_u_max[k] < v[k] ? " + n +
       "_u_max[k] : v[k]);\n    u[k] = (float)v[k];\n  }\n"
       "  s->started = 1;\n}\n\n";
  return t;
}

std::string c_interface(const std::string &n) {
  const std::string N = upper(n);
  return "void " + n + "_reset(" + n + "_state *s)\n{\n  unsigned i;\n  for (i = 0; i < " + N +
         "_N_OUTPUT; ++i) s->z[i] = 0;\n  for (i = 0; i < " + N +
         "_N_INPUT; ++i) {\n    s->q[i] = 0;\n"
         "    s->u_clamped[i] = 0;\n  }\n  s->started = 0;\n}\n\nvoid " +
         n + "_init(" + n + "_state *s)\n{\n  " + n + "_reset(s);\n}\n\nunsigned long " + n +
         "_state_size(void)\n{\n  return (unsigned long)sizeof(" + n + "_state);\n}\n\nvoid " + n +
         "_dimensions(unsigned *nx, unsigned *ny, unsigned *nu)\n{\n"
         "  if (nx) *nx = " +
         N + "_N_STATE;\n  if (ny) *ny = " + N + "_N_OUTPUT;\n  if (nu) *nu = " + N +
         "_N_INPUT;\n}\n\nconst char *" + n + "_metadata(void)\n{\n  return " + n + "_metadata_text;\n}\n";
}

std::string c_text(const ControllerModel &m, const std::string &n) {
  std::string t = c_prelude(m, n) + c_metadata(m, n) + "\n" + c_constants(m, n);
  if (m.prior) t += c_law_constants(*m.prior, n);
  if (m.policy) t += c_weights(m, n) + c_observation_tables(m, n);
  if (m.integral_error) t += c_integrate(m, n);
  if (m.policy) t += c_observe(m, n) + c_dense(m, n) + c_policy(m, n);
  if (m.prior) t += c_pi_loop(*m.prior, n) + c_prior(*m.prior, n);
  return t + c_step(m, n) + c_interface(n);
}

}  // namespace

std::vector<std::string> write_c_export(const ControllerModel &model, const std::string &dir,
                                        const std::string &name) {
  check_model(model, name);
  const std::string header = dir + "/" + name + ".h", source = dir + "/" + name + ".c";
  write_file_atomic(header, header_text(model, name));
  write_file_atomic(source, c_text(model, name));
  return {header, source};
}

}  // namespace aidrl
