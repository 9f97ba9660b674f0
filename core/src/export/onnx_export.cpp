/// @file onnx_export.cpp
/// write_onnx_export: the controller as an ONNX model (opset 13, float32,
/// a symbolic batch dimension "N") and beside it <name>_check.py, which
/// checks the file with onnx.checker and runs it with its own numpy
/// interpreter (onnx_check_script.hpp).
///
/// The model is encoded with the small protobuf encoder of
/// protobuf_writer.hpp rather than libprotobuf: Debian has no C++ ONNX
/// writer library, and libprotobuf would need protoc and onnx.proto at
/// build time for the ten or so messages written here. The field numbers
/// are onnx.proto's (onnx/onnx.proto in the ONNX repository), named below.
///
/// The graph is the control step of controller_model.hpp without its
/// memory: observation mapping (Mul/Add per entry, z by Div and Clip),
/// Concat in the observation's order, the dense layers (MatMul with W^T,
/// Add, Tanh/Relu), u_residual = action_scale * action; then u = P law(y, r)
/// (+ clamp) + u_residual, or action_offset + u_residual. A prior with
/// memory (a PI law) stays outside: the caller adds its u_prior.
#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>

#include "onnx_check_script.hpp"
#include "protobuf_writer.hpp"

#include <cmath>
#include <limits>

namespace aidrl {

namespace {

// ---- onnx.proto field numbers (message.field) ----
constexpr uint32_t kModelIrVersion = 1;        // ModelProto.ir_version (int64)
constexpr uint32_t kModelProducerName = 2;     // ModelProto.producer_name
constexpr uint32_t kModelProducerVersion = 3;  // ModelProto.producer_version
constexpr uint32_t kModelDocString = 6;        // ModelProto.doc_string
constexpr uint32_t kModelGraph = 7;            // ModelProto.graph (GraphProto)
constexpr uint32_t kModelOpsetImport = 8;      // ModelProto.opset_import (OperatorSetIdProto)
constexpr uint32_t kModelMetadataProps = 14;   // ModelProto.metadata_props (StringStringEntryProto)
constexpr uint32_t kOpsetDomain = 1;           // OperatorSetIdProto.domain
constexpr uint32_t kOpsetVersion = 2;          // OperatorSetIdProto.version (int64)
constexpr uint32_t kEntryKey = 1;              // StringStringEntryProto.key
constexpr uint32_t kEntryValue = 2;            // StringStringEntryProto.value
constexpr uint32_t kGraphNode = 1;             // GraphProto.node (NodeProto)
constexpr uint32_t kGraphName = 2;             // GraphProto.name
constexpr uint32_t kGraphInitializer = 5;      // GraphProto.initializer (TensorProto)
constexpr uint32_t kGraphDocString = 10;       // GraphProto.doc_string
constexpr uint32_t kGraphInput = 11;           // GraphProto.input (ValueInfoProto)
constexpr uint32_t kGraphOutput = 12;          // GraphProto.output (ValueInfoProto)
constexpr uint32_t kNodeInput = 1;             // NodeProto.input
constexpr uint32_t kNodeOutput = 2;            // NodeProto.output
constexpr uint32_t kNodeName = 3;              // NodeProto.name
constexpr uint32_t kNodeOpType = 4;            // NodeProto.op_type
constexpr uint32_t kNodeAttribute = 5;         // NodeProto.attribute (AttributeProto)
constexpr uint32_t kAttrName = 1;              // AttributeProto.name
constexpr uint32_t kAttrInt = 3;               // AttributeProto.i (int64)
constexpr uint32_t kAttrType = 20;             // AttributeProto.type (AttributeType)
constexpr int64_t kAttrTypeInt = 2;            // AttributeProto.AttributeType.INT
constexpr uint32_t kValueName = 1;             // ValueInfoProto.name
constexpr uint32_t kValueType = 2;             // ValueInfoProto.type (TypeProto)
constexpr uint32_t kTypeTensor = 1;            // TypeProto.tensor_type (TypeProto.Tensor)
constexpr uint32_t kTensorTypeElem = 1;        // TypeProto.Tensor.elem_type (int32)
constexpr uint32_t kTensorTypeShape = 2;       // TypeProto.Tensor.shape (TensorShapeProto)
constexpr uint32_t kShapeDim = 1;              // TensorShapeProto.dim (Dimension)
constexpr uint32_t kDimValue = 1;              // TensorShapeProto.Dimension.dim_value (int64)
constexpr uint32_t kDimParam = 2;              // TensorShapeProto.Dimension.dim_param
constexpr uint32_t kTensorDims = 1;            // TensorProto.dims (repeated int64, unpacked)
constexpr uint32_t kTensorDataType = 2;        // TensorProto.data_type (int32)
constexpr uint32_t kTensorFloatData = 4;       // TensorProto.float_data (packed float)
constexpr uint32_t kTensorInt64Data = 7;       // TensorProto.int64_data (packed int64)
constexpr uint32_t kTensorName = 8;            // TensorProto.name
constexpr int64_t kTypeFloat = 1;              // TensorProto.DataType.FLOAT
constexpr int64_t kTypeInt64 = 7;              // TensorProto.DataType.INT64

// IR version 8 (ONNX 1.10 on) and opset 13: read by every runtime of the
// last years, and enough for every operator used here.
constexpr int64_t kIrVersion = 8;
constexpr int64_t kOpset = 13;

/// The graph under construction: nodes in topological order (the order
/// they are added), initializers, inputs and outputs.
class OnnxGraph {
 public:
  /// A node `op(inputs) -> out`, with an int attribute when attr is set.
  std::string node(const std::string &op, const std::vector<std::string> &inputs, const std::string &out,
                   const char *attr = nullptr, int64_t attr_value = 0) {
    ProtoWriter n;
    for (const std::string &in : inputs) n.bytes(kNodeInput, in);
    n.bytes(kNodeOutput, out);
    n.bytes(kNodeName, op + "_" + std::to_string(++nodes_count_));
    n.bytes(kNodeOpType, op);
    if (attr) {
      ProtoWriter a;
      a.bytes(kAttrName, attr);
      a.varint(kAttrInt, attr_value);
      a.varint(kAttrType, kAttrTypeInt);
      n.message(kNodeAttribute, a);
    }
    nodes_.message(kGraphNode, n);
    return out;
  }
  /// A float32 initializer of shape dims (empty: a scalar).
  std::string floats(const std::string &name, const std::vector<int64_t> &dims,
                     const std::vector<double> &v) {
    ProtoWriter t;
    t.repeated_int64s(kTensorDims, dims);
    t.varint(kTensorDataType, kTypeFloat);
    t.packed_floats(kTensorFloatData, std::vector<float>(v.begin(), v.end()));
    t.bytes(kTensorName, name);
    initializers_.message(kGraphInitializer, t);
    return name;
  }
  /// A 1-D int64 initializer (Gather indices).
  std::string int64s(const std::string &name, const std::vector<int64_t> &v) {
    ProtoWriter t;
    t.repeated_int64s(kTensorDims, {static_cast<int64_t>(v.size())});
    t.varint(kTensorDataType, kTypeInt64);
    t.packed_int64s(kTensorInt64Data, v);
    t.bytes(kTensorName, name);
    initializers_.message(kGraphInitializer, t);
    return name;
  }
  void input(const std::string &name, uint32_t width) {
    inputs_.message(kGraphInput, value_info(name, width));
  }
  void output(const std::string &name, uint32_t width) {
    outputs_.message(kGraphOutput, value_info(name, width));
  }

  ProtoWriter encode(const std::string &name, const std::string &doc) const {
    ProtoWriter g;
    g.append(nodes_);
    g.bytes(kGraphName, name);
    g.append(initializers_);
    g.bytes(kGraphDocString, doc);
    g.append(inputs_);
    g.append(outputs_);
    return g;
  }

 private:
  /// A float32 tensor of shape [N, width], N symbolic (the batch).
  static ProtoWriter value_info(const std::string &name, uint32_t width) {
    ProtoWriter batch, cols, shape, tensor, type, v;
    batch.bytes(kDimParam, "N");
    cols.varint(kDimValue, width);
    shape.message(kShapeDim, batch);
    shape.message(kShapeDim, cols);
    tensor.varint(kTensorTypeElem, kTypeFloat);
    tensor.message(kTensorTypeShape, shape);
    type.message(kTypeTensor, tensor);
    v.bytes(kValueName, name);
    v.message(kValueType, type);
    return v;
  }
  ProtoWriter nodes_, initializers_, inputs_, outputs_;
  int nodes_count_ = 0;
};

bool all_equal(const std::vector<double> &v) {
  for (double a : v)
    if (a != v.front()) return false;
  return true;
}

/// in clamped to [lo, hi] per column: Clip when every column has the same
/// bounds (Clip takes scalars only), else Max and Min with vectors.
std::string clamp(OnnxGraph &g, const std::string &in, const std::vector<double> &lo,
                  const std::vector<double> &hi, const std::string &out) {
  const int64_t n = static_cast<int64_t>(lo.size());
  if (all_equal(lo) && all_equal(hi))
    return g.node("Clip", {in, g.floats(out + "_min", {}, {lo[0]}), g.floats(out + "_max", {}, {hi[0]})},
                  out);
  const std::string low = g.node("Max", {in, g.floats(out + "_min", {n}, lo)}, out + "_low");
  return g.node("Min", {low, g.floats(out + "_max", {n}, hi)}, out);
}

/// Columns idx of source (width columns): the source itself when idx is
/// 0..width-1, else a Gather along axis 1.
std::string columns(OnnxGraph &g, const std::string &source, uint32_t width, const std::vector<int64_t> &idx,
                    const std::string &out) {
  bool identity = idx.size() == width;
  for (std::size_t i = 0; identity && i < idx.size(); ++i) identity = idx[i] == static_cast<int64_t>(i);
  if (identity) return source;
  return g.node("Gather", {source, g.int64s(out + "_index", idx)}, out, "axis", 1);
}

/// One run of consecutive observation entries of one kind, mapped.
std::string observation_block(OnnxGraph &g, const ControllerModel &m, std::size_t first, std::size_t end,
                              const std::string &p) {
  using Kind = ObservationEntry::Kind;
  const Kind kind = m.observation[first].kind;
  const int64_t n = static_cast<int64_t>(end - first);
  std::vector<int64_t> idx;
  std::vector<double> a, b, clip_lo, clip_hi;
  for (std::size_t i = first; i < end; ++i) {
    const ObservationEntry &o = m.observation[i];
    idx.push_back(o.of);
    if (kind == Kind::IntegralError) {
      a.push_back(o.scale);
      const double c = o.clip > 0.0 ? o.clip : std::numeric_limits<double>::infinity();
      clip_lo.push_back(-c);
      clip_hi.push_back(c);
    } else {
      // 2 (s - lo) / (hi - lo) - 1 = s a + b
      a.push_back(2.0 / (o.hi - o.lo));
      b.push_back(-2.0 * o.lo / (o.hi - o.lo) - 1.0);
    }
  }
  if (kind == Kind::IntegralError) {
    const std::string z = columns(g, "z", m.n_output(), idx, p + "_z");
    const std::string scaled = g.node("Div", {z, g.floats(p + "_scale", {n}, a)}, p + "_scaled");
    if (std::isinf(clip_hi[0]) && all_equal(clip_hi)) return scaled;
    return clamp(g, scaled, clip_lo, clip_hi, p + "_clipped");
  }
  const bool state = kind == Kind::State;
  const std::string s =
      columns(g, state ? "x" : "r", state ? m.n_state() : m.n_output(), idx, p + (state ? "_x" : "_r"));
  const std::string mul = g.node("Mul", {s, g.floats(p + "_gain", {n}, a)}, p + "_mul");
  return g.node("Add", {mul, g.floats(p + "_offset", {n}, b)}, p + "_mapped");
}

/// The observation tensor [N, n_obs], in the model's order.
std::string observation(OnnxGraph &g, const ControllerModel &m) {
  std::vector<std::string> blocks;
  for (std::size_t first = 0; first < m.observation.size();) {
    std::size_t end = first + 1;
    while (end < m.observation.size() && m.observation[end].kind == m.observation[first].kind) ++end;
    blocks.push_back(observation_block(g, m, first, end, "obs" + std::to_string(blocks.size())));
    first = end;
  }
  if (blocks.size() == 1) return blocks.front();
  return g.node("Concat", blocks, "observation", "axis", 1);
}

/// The policy's layers on obs; returns the action tensor [N, n_input].
std::string policy(OnnxGraph &g, const PolicyModel &pm, std::string h) {
  for (std::size_t k = 0; k < pm.layers.size(); ++k) {
    const DenseLayerModel &l = pm.layers[k];
    const std::string p = "layer" + std::to_string(k);
    std::vector<double> wt(l.weights.size());  // W^T: [n_in, n_out], so that h W^T is [N, n_out]
    for (uint32_t o = 0; o < l.n_out; ++o)
      for (uint32_t i = 0; i < l.n_in; ++i)
        wt[static_cast<std::size_t>(i) * l.n_out + o] = l.weights[static_cast<std::size_t>(o) * l.n_in + i];
    const std::string mm =
        g.node("MatMul", {h, g.floats(p + "_weight_t", {l.n_in, l.n_out}, wt)}, p + "_matmul");
    h = g.node("Add", {mm, g.floats(p + "_bias", {l.n_out}, l.bias)}, p + "_linear");
    if (l.activation == LayerActivation::Tanh) h = g.node("Tanh", {h}, p + "_tanh");
    if (l.activation == LayerActivation::Relu) h = g.node("Relu", {h}, p + "_relu");
  }
  return h;
}

/// u = P law(y, r) (clamped when the law clamps) + u_residual.
void p_law_output(OnnxGraph &g, const ControllerModel &m, const PriorLaw &law) {
  const int64_t nu = m.n_input();
  const std::string e = g.node("Sub", {"r", "y"}, "error");
  const std::vector<int64_t> pairing(law.pairing.begin(), law.pairing.end());
  const std::string loop_e = columns(g, e, m.n_output(), pairing, "loop_error");
  const std::string p = g.node("Mul", {loop_e, g.floats("prior_kp", {nu}, law.kp)}, "prior_p");
  std::string prior =
      g.node("Add", {p, g.floats("prior_u0", {nu}, law.u0)}, law.clamp ? "prior_raw" : "u_prior");
  if (law.clamp) prior = clamp(g, prior, law.u_min, law.u_max, "u_prior");
  g.node("Add", {prior, "u_residual"}, "u");
}

/// The entries index existing signals and can be mapped, so the graph is
/// valid (a bad index would only show when a runtime runs it).
void check_observation(const ControllerModel &m, const std::string &where) {
  using Kind = ObservationEntry::Kind;
  for (std::size_t i = 0; i < m.observation.size(); ++i) {
    const ObservationEntry &o = m.observation[i];
    const uint32_t limit = o.kind == Kind::State ? m.n_state() : m.n_output();
    const bool z = o.kind == Kind::IntegralError;
    if (o.of >= limit || (z && (o.scale == 0.0 || !m.integral_error)) || (!z && o.hi == o.lo))
      throw Error(where + ": observation entry " + std::to_string(i) + " (of " + std::to_string(o.of) +
                  ") indexes no signal, has an empty range or a zero scale, or is an integral error without "
                  "integral_error: the model is inconsistent");
  }
}

/// A P law's vectors have one entry per input and pair existing outputs.
void check_p_law(const ControllerModel &m, const PriorLaw &law, const std::string &where) {
  const std::size_t nu = m.n_input();
  bool ok = law.pairing.size() == nu && law.kp.size() == nu && law.u0.size() == nu &&
            law.u_min.size() == nu && law.u_max.size() == nu;
  for (uint32_t j : law.pairing) ok = ok && j < m.n_output();
  if (!ok)
    throw Error(where + ": the prior's law needs pairing, kp, u0, u_min and u_max with " +
                std::to_string(nu) + " entries, one per input, each pairing an output below " +
                std::to_string(m.n_output()) + ": the model is inconsistent");
}

void check_model(const ControllerModel &m, const std::string &name) {
  const std::string where = "the ONNX export '" + name + "'";
  if (!m.policy || m.policy->layers.empty())
    throw Error(where +
                ": the controller has no policy (a prior alone); export it with --format c or matlab");
  const std::string bad = export_name_problem(name);
  if (!bad.empty()) throw Error("the export name '" + name + "' " + bad);
  const std::vector<DenseLayerModel> &ls = m.policy->layers;
  for (std::size_t k = 0; k < ls.size(); ++k) {
    const uint32_t want_in = k == 0 ? m.n_obs() : ls[k - 1].n_out;
    if (ls[k].n_in != want_in || ls[k].weights.size() != std::size_t{ls[k].n_in} * ls[k].n_out ||
        ls[k].bias.size() != ls[k].n_out)
      throw Error(where + ": policy layer " + std::to_string(k) + " does not fit (n_in " +
                  std::to_string(ls[k].n_in) + ", expected " + std::to_string(want_in) +
                  "; weights n_out x n_in, bias n_out): the model is inconsistent");
  }
  if (ls.back().n_out != m.n_input() || m.action_scale.size() != m.n_input() ||
      (!m.prior && m.action_offset.size() != m.n_input()))
    throw Error(where + ": the policy's last layer, action_scale and action_offset need " +
                std::to_string(m.n_input()) + " entries, one per input: the model is inconsistent");
  check_observation(m, where);
  if (m.prior && !m.prior->has_memory()) check_p_law(m, *m.prior, where);
}

std::string joined(const std::vector<SignalModel> &s, std::string SignalModel::*field) {
  std::string out;
  for (const SignalModel &v : s) out += (out.empty() ? "" : ",") + v.*field;
  return out;
}

std::string joined(const std::vector<double> &v) {
  std::string out;
  for (double a : v) out += (out.empty() ? "" : ",") + csv_number(a);
  return out;
}

std::string observation_text(const ControllerModel &m) {
  std::string out;
  for (const ObservationEntry &o : m.observation) {
    if (!out.empty()) out += "; ";
    if (o.kind == ObservationEntry::Kind::IntegralError)
      out += o.clip > 0.0 ? "clip(z[" + std::to_string(o.of) + "] / " + csv_number(o.scale) + ", +-" +
                                csv_number(o.clip) + ")"
                          : "z[" + std::to_string(o.of) + "] / " + csv_number(o.scale) + " (no clip)";
    else
      out += std::string(o.kind == ObservationEntry::Kind::State ? "x[" : "r[") + std::to_string(o.of) +
             "] from [" + csv_number(o.lo) + ", " + csv_number(o.hi) + "] to [-1, 1]";
  }
  return out;
}

std::string law_text(const PriorLaw &l) {
  static const char *const schemes[] = {"none", "conditional", "back_calculation"};
  std::string out = "pi_loops pairing=";
  for (std::size_t k = 0; k < l.pairing.size(); ++k) out += (k ? "," : "") + std::to_string(l.pairing[k]);
  out += " kp=" + joined(l.kp) + " ki=" + joined(l.ki) + " u0=" + joined(l.u0) + " u_min=" + joined(l.u_min) +
         " u_max=" + joined(l.u_max) + " anti_windup=" + schemes[static_cast<int>(l.anti_windup)] +
         " tracking_gain=" + csv_number(l.tracking_gain) + " sample_time_s=" + csv_number(l.sample_time_s) +
         " clamp=" + (l.clamp ? "true" : "false");
  if (l.start_input) out += " start_input=" + joined(*l.start_input);
  return out;
}

std::vector<std::pair<std::string, std::string>> metadata(const ControllerModel &m) {
  const ControllerProvenance &p = m.provenance;
  std::vector<std::pair<std::string, std::string>> md = {
      {"aidrl_version", p.aidrl_version},
      {"manifest_path", p.manifest_path},
      {"manifest_hash", p.manifest_hash},
      {"plant_plugin", p.plant_plugin},
      {"prior_plugin", p.prior_plugin},
      {"learner_plugin", p.learner_plugin},
      {"checkpoint", p.checkpoint},
      {"trained_steps", std::to_string(p.trained_steps)},
      {"sample_time_s", csv_number(m.sample_time_s)},
      {"state_names", joined(m.states, &SignalModel::name)},
      {"state_units", joined(m.states, &SignalModel::unit)},
      {"output_names", joined(m.outputs, &SignalModel::name)},
      {"output_units", joined(m.outputs, &SignalModel::unit)},
      {"input_names", joined(m.inputs, &SignalModel::name)},
      {"input_units", joined(m.inputs, &SignalModel::unit)},
      {"observation", observation_text(m)},
      {"integral_error", m.integral_error ? "true" : "false"},
      {"action_scale", joined(m.action_scale)},
      {"policy_precision", m.policy->float32 ? "float32" : "float64 learner, exported in float32"}};
  std::vector<double> lo, hi;
  for (const SignalModel &s : m.inputs) lo.push_back(s.min), hi.push_back(s.max);
  md.emplace_back("input_min", joined(lo));
  md.emplace_back("input_max", joined(hi));
  if (m.prior) md.emplace_back("prior_law", law_text(*m.prior));
  if (!m.prior) md.emplace_back("action_offset", joined(m.action_offset));
  return md;
}

std::string doc_text(const ControllerModel &m, const std::string &name) {
  std::string d =
      "aidrl controller '" + name + "' (float32, batch N): inputs x (states) and r (set points)" +
      (m.integral_error ? " and z (integrated error)" : "") +
      " in the plant's units; output u_residual = action_scale * policy(observation), in input units.";
  if (m.integral_error)
    d +=
        " z is integrated by the caller: from the second step on, z += (r - y) * Ts per output, skipped while the "
        "previous input (clamped to its bounds) sat at its maximum with r - y > 0 or at its minimum with r - y < 0 "
        "(with as many inputs as outputs).";
  if (!m.prior)
    d += " There is no prior: output u = action_offset + u_residual is the input to apply.";
  else if (!m.prior->has_memory())
    d +=
        " The prior's P law is included: input y (outputs), output u = prior(y, r) + u_residual is the input to "
        "apply.";
  else
    d +=
        " The prior (PI, with its integrator) stays outside this model: apply u = u_prior + u_residual, with "
        "u_prior from the prior's law (metadata prior_law).";
  return d + " The plant saturates u to [input_min, input_max]; the safety supervisor is not part of it.";
}

/// The whole ModelProto.
std::string encode_model(const ControllerModel &m, const std::string &name) {
  OnnxGraph g;
  g.input("x", m.n_state());
  g.input("r", m.n_output());
  if (m.integral_error) g.input("z", m.n_output());
  const bool p_law = m.prior && !m.prior->has_memory();
  if (p_law) g.input("y", m.n_output());
  const std::string action = policy(g, *m.policy, observation(g, m));
  g.node("Mul", {action, g.floats("action_scale", {m.n_input()}, m.action_scale)}, "u_residual");
  g.output("u_residual", m.n_input());
  if (p_law) g.output("u", m.n_input());
  if (p_law) p_law_output(g, m, *m.prior);
  if (!m.prior) g.node("Add", {g.floats("action_offset", {m.n_input()}, m.action_offset), "u_residual"}, "u");
  if (!m.prior) g.output("u", m.n_input());

  const std::string doc = doc_text(m, name);
  ProtoWriter model, opset;
  model.varint(kModelIrVersion, kIrVersion);
  opset.bytes(kOpsetDomain, "");
  opset.varint(kOpsetVersion, kOpset);
  model.message(kModelOpsetImport, opset);
  model.bytes(kModelProducerName, "aidrl");
  model.bytes(kModelProducerVersion, m.provenance.aidrl_version);
  model.bytes(kModelDocString, doc);
  model.message(kModelGraph, g.encode(name, doc));
  for (const auto &[key, value] : metadata(m)) {
    ProtoWriter e;
    e.bytes(kEntryKey, key);
    e.bytes(kEntryValue, value);
    model.message(kModelMetadataProps, e);
  }
  return model.data();
}

}  // namespace

std::vector<std::string> write_onnx_export(const ControllerModel &model, const std::string &dir,
                                           const std::string &name) {
  check_model(model, name);
  const std::string onnx_path = dir + "/" + name + ".onnx", script_path = dir + "/" + name + "_check.py";
  write_file_atomic(onnx_path, encode_model(model, name));
  write_file_atomic(script_path, onnx_check_script(name));
  return {onnx_path, script_path};
}

}  // namespace aidrl
