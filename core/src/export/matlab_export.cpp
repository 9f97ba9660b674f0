/// @file matlab_export.cpp
/// write_matlab_export: the control step of controller_model.hpp as a
/// MATLAB/Octave function file, line for line the steps of
/// ControllerModelRunner::step (controller_runner.cpp), so that a reader can
/// check one against the other. Only syntax both languages share: '%'
/// comments, '~=' and 'end'. The model's constants are printed exactly
/// (%.17g), the float32 network's weights as the floats the learner holds
/// (%.9g reads back to the same float), in <name>_weights.m: a .mat file
/// would need MATLAB's library (or a hand-written MAT-file v5 writer) to be
/// written portably, while a function file is text both read.
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace aidrl {

namespace {

/// A double as MATLAB source that reads back to the same double.
std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The float nearest v (as the learner's float32 code casts it), with the
/// nine digits that read back to that float.
std::string num32(double v) {
  const float f = static_cast<float>(v);
  if (!std::isfinite(f)) return num(static_cast<double>(f));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
  return buf;
}

/// A column vector literal.
std::string column(const std::vector<double> &v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "; " : "") + num(v[i]);
  return s + "]";
}

/// User text (signal names, paths) made safe for one comment line: a
/// newline in a name would otherwise end the comment and become code.
std::string text(const std::string &s) {
  std::string out;
  for (char c : printable(s, kQuotePathMaxBytes))
    out += c == '\n' ? "\\n" : c == '\r' ? "\\r" : std::string(1, c);
  return out;
}

std::string upper(std::string s) {
  for (char &c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

/// Which bound of an anti-windup scheme, and its name, for the help text.
const char *scheme_name(AntiWindupScheme s) {
  switch (s) {
    case AntiWindupScheme::None: return "none";
    case AntiWindupScheme::Conditional: return "conditional integration";
    case AntiWindupScheme::BackCalculation: return "back-calculation";
  }
  return "?";
}

/// Throws Error when the model's parts do not fit together: the generated
/// code indexes them without checks.
void check_model(const ControllerModel &m) {
  const std::size_t nu = m.n_input();
  auto fail = [](const std::string &what) {
    throw Error("matlab export: the controller model is inconsistent: " + what +
                " (describe_controller builds consistent models; check a hand-built one)");
  };
  if (nu == 0) fail("it has no inputs");
  if (m.sample_time_s <= 0.0) fail("the sample time is not > 0");
  if (m.prior) {
    const PriorLaw &l = *m.prior;
    if (l.pairing.size() != nu || l.kp.size() != nu || l.ki.size() != nu || l.u0.size() != nu ||
        l.u_min.size() != nu || l.u_max.size() != nu || (l.start_input && l.start_input->size() != nu))
      fail("the prior's law does not have one entry per input");
    for (uint32_t p : l.pairing)
      if (p >= m.n_output()) fail("the prior pairs an input with output " + std::to_string(p + 1));
  } else if (m.action_offset.size() != nu) {
    fail("action_offset does not have one entry per input");
  }
  for (const ObservationEntry &o : m.observation) {
    const std::size_t n = o.kind == ObservationEntry::Kind::State ? m.n_state() : m.n_output();
    if (o.of >= n)
      fail("an observation entry names signal " + std::to_string(o.of + 1) + " of " + std::to_string(n));
    if (o.kind == ObservationEntry::Kind::IntegralError && !m.integral_error)
      fail("an observation entry reads the integrated error, but integral_error is off");
  }
  if (!m.policy) return;
  if (m.policy->layers.empty()) fail("the policy has no layers");
  if (m.action_scale.size() != nu) fail("action_scale does not have one entry per input");
  uint32_t width = m.n_obs();
  for (std::size_t i = 0; i < m.policy->layers.size(); ++i) {
    const DenseLayerModel &l = m.policy->layers[i];
    if (l.n_in != width || l.weights.size() != std::size_t{l.n_in} * l.n_out || l.bias.size() != l.n_out)
      fail("layer " + std::to_string(i + 1) + " of the policy does not fit its input or its own sizes");
    width = l.n_out;
  }
  if (width != nu)
    fail("the policy's last layer has " + std::to_string(width) + " outputs, not one per input");
}

void signal_lines(std::ostringstream &o, const char *var, const std::vector<SignalModel> &signals,
                  const char *range_word) {
  for (std::size_t i = 0; i < signals.size(); ++i)
    o << "%       " << var << "(" << i + 1 << ")  " << text(signals[i].name) << " [" << text(signals[i].unit)
      << "], " << range_word << " [" << num(signals[i].min) << ", " << num(signals[i].max) << "]\n";
}

std::string elements(uint32_t n) { return std::to_string(n) + (n == 1 ? " element" : " elements"); }

std::string or_none(const std::string &s) { return s.empty() ? "(none)" : text(s); }

/// The help text's second half: what the step computes, its precision, the
/// weights file, what is left out and where it came from.
std::string help_structure(const ControllerModel &m, const std::string &name) {
  const ControllerProvenance &p = m.provenance;
  std::ostringstream o;
  o << "%   Each step (as aidrl's ClosedLoop::control_at):\n";
  if (m.integral_error)
    o << "%     1. z = z + (r - y) * Ts for each output from the second step on, held\n"
      << "%        while the previous clamped input sat at the bound the error pushes on;\n";
  if (m.policy)
    o << "%     2. the learner's observation: x and r mapped onto [-1, 1], z scaled and clipped;\n";
  if (m.prior)
    o << "%     3. the prior: one PI loop per input (anti-windup: " << scheme_name(m.prior->anti_windup)
      << ");\n";
  else
    o << "%     3. no prior: the offset u = " << column(m.action_offset) << ";\n";
  if (m.policy) {
    o << "%     4. u = u_prior + action_scale .* policy(obs), the network\n%        " << m.n_obs();
    for (const DenseLayerModel &l : m.policy->layers)
      o << " -> " << l.n_out
        << (l.activation == LayerActivation::Tanh   ? " tanh"
            : l.activation == LayerActivation::Relu ? " relu"
                                                    : "");
    o << ";\n";
  }
  o << "%     5. u clamped to its bounds is kept for the next step.\n%\n";
  if (m.policy && m.policy->float32)
    o << "%   Precision: double, except the network, which runs in single precision\n"
      << "%   (single(W) * single(a) + single(b), tanh of single) as the learner computes\n"
      << "%   it, so u matches aidrl's to float rounding (about 1e-6 of the action scale).\n";
  else
    o << "%   Precision: double throughout, as aidrl computes it.\n";
  if (m.policy)
    o << "%   Weights: " << name << "_weights.m, read once into a persistent variable (run\n"
      << "%   'clear " << name << "' after re-exporting). They are text, printed exactly (%.9g for\n"
      << "%   float32 values, %.17g otherwise): a .mat file cannot be written portably\n"
      << "%   without MATLAB's own library.\n";
  o << "%   Not included: aidrl's safety supervisor (its [safety] limits and interlocks);\n"
    << "%   the target must keep its own.\n%\n"
    << "%   Provenance:\n%     aidrl version: " << or_none(p.aidrl_version)
    << "\n%     manifest: " << or_none(p.manifest_path) << " (hash " << or_none(p.manifest_hash)
    << ")\n%     plant plugin: " << or_none(p.plant_plugin) << "; prior plugin: " << or_none(p.prior_plugin)
    << "; learner plugin: " << or_none(p.learner_plugin) << "\n%     checkpoint: " << or_none(p.checkpoint)
    << "; trained steps: " << p.trained_steps
    << "\n%   Generated by aidrl export: export again rather than edit.\n";
  return o.str();
}

std::string help_text(const ControllerModel &m, const std::string &name) {
  std::ostringstream o;
  o << "%" << upper(name) << "  The controller exported by aidrl: one control step per call.\n"
    << "%   state = " << name << "() returns a fresh controller state: a struct with the\n"
    << "%   integrated error z (" << m.n_output() << "x1), the PI integrators q (" << m.n_input()
    << "x1), the previous\n%   clamped input u_clamped (" << m.n_input() << "x1) and the flag started.\n"
    << "%   [u, state] = " << name << "(state, x, y, r) runs one control step and returns\n"
    << "%   the input to apply and the state to pass to the next call.\n%\n"
    << "%   Sample time: Ts = " << num(m.sample_time_s) << " s (call once per sample).\n"
    << "%   Inputs (row or column vectors of doubles, in the plant's units):\n"
    << "%     x  the measured state, " << elements(m.n_state()) << ":\n";
  signal_lines(o, "x", m.states, "nominal range");
  o << "%     y  the measured output, " << elements(m.n_output()) << ":\n";
  signal_lines(o, "y", m.outputs, "nominal range");
  o << "%     r  the set point of each output, " << elements(m.n_output()) << ", in y's units.\n"
    << "%   Output:\n%     u  the input to apply (a column), " << elements(m.n_input()) << ":\n";
  signal_lines(o, "u", m.inputs, "bounds");
  o << "%     u is not clamped: the plant saturates it; the controller's memory uses\n"
    << "%     u clamped to the bounds.\n%\n"
    << "%   Call order: state = " << name << "() at the start of each run (again for a\n"
    << "%   new run); then every Ts: measure x and y, [u, state] = " << name << "(state, x, y, r),\n"
    << "%   apply u.\n%\n";
  return o.str() + help_structure(m, name);
}

/// The function line, the fresh state, the argument checks and the constants.
std::string step_head(const ControllerModel &m, const std::string &name) {
  std::ostringstream o;
  o << "function [u, state] = " << name << "(state, x, y, r)\n" << help_text(m, name) << "\n";
  if (m.policy) o << "  persistent W\n";
  o << "  if nargin == 0\n"
    << "    u = struct('z', zeros(" << m.n_output() << ", 1), 'q', zeros(" << m.n_input()
    << ", 1), 'u_clamped', zeros(" << m.n_input() << ", 1), 'started', false);\n"
    << "    state = u;\n    return;\n  end\n"
    << "  if nargin ~= 4\n    error('" << name << ":arguments', '" << name << ": call state = " << name
    << "() or [u, state] = " << name << "(state, x, y, r)');\n  end\n";
  if (m.policy) o << "  if isempty(W)\n    W = " << name << "_weights();\n  end\n";
  o << "  [x, y, r] = check_arguments(state, x, y, r);\n"
    << "  Ts = " << num(m.sample_time_s) << ";\n";
  std::vector<double> lo, hi;
  for (const SignalModel &s : m.inputs) lo.push_back(s.min), hi.push_back(s.max);
  o << "  u_min = " << column(lo) << ";\n  u_max = " << column(hi) << ";\n";
  return o.str();
}

std::string step_integral_error(const ControllerModel &m) {
  if (!m.integral_error) return "";
  std::ostringstream o;
  o << "  % 1. The integrated error, from the second step after a reset on";
  const bool held = m.n_input() == m.n_output();
  o << (held ? "; not while the\n  %    previous clamped input sat at the bound the error pushes it past.\n"
             : ".\n");
  o << "  if state.started\n    for j = 1:" << m.n_output() << "\n      e = r(j) - y(j);\n";
  if (held)
    o << "      held = (state.u_clamped(j) >= u_max(j) && e > 0) || (state.u_clamped(j) <= u_min(j) && e < 0);\n"
      << "      if ~held\n        state.z(j) = state.z(j) + e * Ts;\n      end\n";
  else
    o << "      state.z(j) = state.z(j) + e * Ts;\n";
  o << "    end\n  end\n";
  return o.str();
}

/// A number as an operand: negative ones in parentheses, for reading.
std::string operand(double v) { return v < 0 ? "(" + num(v) + ")" : num(v); }

std::string step_observation(const ControllerModel &m) {
  if (!m.policy) return "";
  std::ostringstream o;
  o << "  % 2. The learner's observation.\n  obs = zeros(" << m.n_obs() << ", 1);\n";
  for (uint32_t i = 0; i < m.n_obs(); ++i) {
    const ObservationEntry &e = m.observation[i];
    o << "  obs(" << i + 1 << ") = ";
    if (e.kind == ObservationEntry::Kind::IntegralError) {
      const std::string v = "state.z(" + std::to_string(e.of + 1) + ") / " + operand(e.scale);
      o << (e.clip > 0.0 ? "min(max(" + v + ", " + num(-e.clip) + "), " + num(e.clip) + ")" : v)
        << ";  % integrated error of " << text(m.outputs[e.of].name) << "\n";
    } else {
      const bool state = e.kind == ObservationEntry::Kind::State;
      const std::string s = (state ? "x(" : "r(") + std::to_string(e.of + 1) + ")";
      o << "2 * (" << s << " - " << operand(e.lo) << ") / " << operand(e.hi - e.lo) << " - 1;  % "
        << (state ? "state " + text(m.states[e.of].name) : "set point of " + text(m.outputs[e.of].name))
        << "\n";
    }
  }
  return o.str();
}

std::string step_prior(const ControllerModel &m) {
  std::ostringstream o;
  if (!m.prior) {
    o << "  % 3. No prior: the action offset.\n  u = " << column(m.action_offset) << ";\n";
    return o.str();
  }
  const PriorLaw &l = *m.prior;
  std::vector<double> pairing;
  for (uint32_t p : l.pairing) pairing.push_back(p + 1.0);
  o << "  % 3. The prior: one PI loop per input k, driven by the error of output pairing(k).\n"
    << "  pairing = " << column(pairing) << ";\n  kp = " << column(l.kp) << ";\n  ki = " << column(l.ki)
    << ";\n  u0 = " << column(l.u0) << ";\n  law_min = " << column(l.u_min)
    << ";\n  law_max = " << column(l.u_max) << ";\n";
  if (l.start_input) o << "  start_input = " << column(*l.start_input) << ";\n";
  o << "  u = zeros(" << m.n_input() << ", 1);\n  for k = 1:" << m.n_input() << "\n"
    << "    e = r(pairing(k)) - y(pairing(k));\n";
  const std::string loop = "[v, state.q(k)] = pi_loop(kp(k), ki(k), u0(k), law_min(k), law_max(k), " +
                           num(l.sample_time_s) + ", " + num(l.tracking_gain) + ", e, state.q(k));\n";
  if (l.start_input)
    o << "    if ~state.started\n      v = start_input(k);\n      state.q(k) = v - kp(k) * e - u0(k);\n"
      << "    else\n      " << loop << "    end\n";
  else
    o << "    " << loop;
  o << (l.clamp ? "    u(k) = min(max(v, law_min(k)), law_max(k));\n" : "    u(k) = v;\n") << "  end\n";
  return o.str();
}

std::string step_policy(const ControllerModel &m) {
  if (!m.policy) return "";
  const bool f32 = m.policy->float32;
  std::ostringstream o;
  o << "  % 4. The learner's mean action, " << (f32 ? "in single precision" : "in double precision")
    << ", scaled onto the input.\n  a = " << (f32 ? "single(obs)" : "obs") << ";\n";
  for (std::size_t i = 0; i < m.policy->layers.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    const std::string affine = "W.W" + n + " * a + W.b" + n;
    switch (m.policy->layers[i].activation) {
      case LayerActivation::Identity: o << "  a = " << affine << ";\n"; break;
      case LayerActivation::Tanh: o << "  a = tanh(" << affine << ");\n"; break;
      case LayerActivation::Relu: o << "  a = max(" << affine << ", 0);\n"; break;
    }
  }
  o << "  u = u + " << column(m.action_scale) << " .* double(a);\n";
  return o.str();
}

/// The local functions: the argument checks and the PI loop of the scheme.
std::string step_helpers(const ControllerModel &m, const std::string &name) {
  std::ostringstream o;
  o << "\nfunction [x, y, r] = check_arguments(state, x, y, r)\n"
    << "  if ~isstruct(state) || ~all(isfield(state, {'z', 'q', 'u_clamped', 'started'}))\n"
    << "    error('" << name << ":state', '" << name << ": state must be the struct that " << name
    << "() returns (fields z, q, u_clamped, started)');\n  end\n"
    << "  x = check_vector(x, " << m.n_state() << ", 'x');\n  y = check_vector(y, " << m.n_output()
    << ", 'y');\n  r = check_vector(r, " << m.n_output() << ", 'r');\nend\n\n"
    << "function v = check_vector(v, n, what)\n  if ~isnumeric(v) || numel(v) ~= n\n"
    << "    error('" << name << ":size', '" << name
    << ": %s must be a numeric vector of %d elements, got %d elements', what, n, numel(v));\n  end\n"
    << "  v = double(v(:));\nend\n";
  if (!m.prior) return o.str();
  o << "\nfunction [v, q] = pi_loop(kp, ki, u0, u_min, u_max, Ts, tracking_gain, e, q)\n"
    << "  p = kp * e;\n  if ki == 0\n    v = p + q + u0;\n    return;\n  end\n"
    << "  dq = ki * Ts * e;\n  w = p + q + dq + u0;\n";
  switch (m.prior->anti_windup) {
    case AntiWindupScheme::None: o << "  q = q + dq;\n  v = w;\n"; break;
    case AntiWindupScheme::Conditional:
      o << "  % Conditional integration: no integration while it would push past a bound.\n"
        << "  if (w > u_max && dq > 0) || (w < u_min && dq < 0)\n    v = p + q + u0;\n    return;\n  end\n"
        << "  q = q + dq;\n  v = w;\n";
      break;
    case AntiWindupScheme::BackCalculation:
      o << "  if w >= u_min && w <= u_max\n    q = q + dq;\n    v = w;\n    return;\n  end\n"
        << "  % Back-calculation: pull the output towards the bound it passed.\n"
        << "  a = tracking_gain * Ts;\n  if w > u_max\n    bound = u_max;\n  else\n    bound = u_min;\n  end\n"
        << "  v = (w + a * bound) / (1 + a);\n  q = v - p - u0;\n";
      break;
  }
  return o.str() + "end\n";
}

std::string step_file(const ControllerModel &m, const std::string &name) {
  return step_head(m, name) + step_integral_error(m) + step_observation(m) + step_prior(m) + step_policy(m) +
         "  % 5. The clamped input, for the anti-windup of the next step.\n"
         "  state.u_clamped = min(max(u, u_min), u_max);\n  state.started = true;\nend\n" +
         step_helpers(m, name);
}

std::string weights_file(const ControllerModel &m, const std::string &name) {
  const bool f32 = m.policy->float32;
  std::ostringstream o;
  o << "function W = " << name << "_weights()\n%" << upper(name) << "_WEIGHTS  The policy network of " << name
    << ".m, one dense layer after another:\n"
    << "%   a = activation(W.Wi * a + W.bi), " << (f32 ? "in single precision" : "in double precision")
    << ". Printed exactly (" << (f32 ? "%.9g of each float" : "%.17g") << ").\n\n  W = struct();\n";
  const char *open = f32 ? "single([" : "[";
  const char *close = f32 ? "]);\n" : "];\n";
  for (std::size_t i = 0; i < m.policy->layers.size(); ++i) {
    const DenseLayerModel &l = m.policy->layers[i];
    o << "  W.W" << i + 1 << " = " << open << "  % " << l.n_out << " x " << l.n_in << "\n";
    for (uint32_t r = 0; r < l.n_out; ++r) {
      o << "   ";
      for (uint32_t c = 0; c < l.n_in; ++c) {
        const double v = l.weights[std::size_t{r} * l.n_in + c];
        o << " " << (f32 ? num32(v) : num(v)) << (c + 1 < l.n_in ? "," : ";");
      }
      o << "\n";
    }
    o << "  " << close << "  W.b" << i + 1 << " = " << open;
    for (uint32_t r = 0; r < l.n_out; ++r) o << (r ? "; " : "") << (f32 ? num32(l.bias[r]) : num(l.bias[r]));
    o << close;
  }
  return o.str() + "end\n";
}

}  // namespace

std::vector<std::string> write_matlab_export(const ControllerModel &model, const std::string &dir,
                                             const std::string &name) {
  if (const std::string problem = export_name_problem(name); !problem.empty())
    throw Error("matlab export: the name " + quoted(name) + " " + problem +
                " (it names the function and its file)");
  check_model(model);
  const std::filesystem::path folder(dir);
  std::vector<std::string> written;
  if (model.policy) {
    written.push_back((folder / (name + "_weights.m")).string());
    write_file_atomic(written.back(), weights_file(model, name));
  }
  written.push_back((folder / (name + ".m")).string());
  write_file_atomic(written.back(), step_file(model, name));
  return written;
}

}  // namespace aidrl
