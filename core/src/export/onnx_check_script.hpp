/// @file onnx_check_script.hpp
/// <name>_check.py, written beside <name>.onnx: a standalone script
/// (python3, numpy and onnx, no onnxruntime) that runs onnx.checker on the
/// file and evaluates its graph with a small numpy interpreter of the
/// operators the export uses, built from the file's own nodes and
/// initializers, so what it checks is the file, not a re-derivation of the
/// network. check_onnx_export (onnx_check.hpp) drives it; its exit status
/// is the contract between the two.
#pragma once

#include <string>

namespace aidrl {

/// Exit statuses of the check script.
enum class OnnxScriptStatus {
  Ok = 0,              ///< checker passed; within the tolerance (when comparing)
  AboveTolerance = 1,  ///< a difference above the tolerance
  CheckerFailed = 2,   ///< the file does not load or onnx.checker rejects it
  MissingModule = 3,   ///< numpy or onnx cannot be imported
  UsageError = 4       ///< a bad argument or CSV
};

inline constexpr const char *kOnnxCheckScriptText = R"PY(#!/usr/bin/env python3
"""Checks and runs @NAME@.onnx, written by `aidrl export --format onnx`.

  python3 @NAME@_check.py                        onnx.checker only
  python3 @NAME@_check.py --inputs IN.csv [--out OUT.csv]
                                                 evaluate the model on each row of IN.csv
  python3 @NAME@_check.py --compare IN.csv [--tolerance 1e-5]
                                                 evaluate and compare with the expected outputs in IN.csv
  --model FILE                                   check another file than the @NAME@.onnx beside this script

IN.csv has a header line; a model input v of width k is read from the
columns v_0 .. v_{k-1} (x_0, r_0, ...), expected outputs likewise
(u_residual_0, u_0). The graph is evaluated in float32 by a small numpy
interpreter of the operators this export uses, built from the file's nodes
and initializers. Needs python3, numpy and onnx only
(apt-get install python3-numpy python3-onnx).
Exit status: 0 ok, 1 a difference above the tolerance, 2 the file does not
load or the ONNX checker rejects it, 3 numpy or onnx missing, 4 a bad
argument or CSV.
"""
import argparse
import csv
import functools
import math
import os
import sys


def say(message):
    # Diagnostics on standard error: with --inputs, standard output is the CSV.
    print(message, file=sys.stderr, flush=True)


def fail(status, message):
    say(message)
    sys.exit(status)


try:
    import numpy as np
except ImportError:
    fail(3, "missing python module numpy: apt-get install python3-numpy")
try:
    import onnx
    from onnx import helper, numpy_helper
except ImportError:
    fail(3, "missing python module onnx: apt-get install python3-onnx")

MODEL_FILE = "@NAME@.onnx"


def load_checked(path):
    try:
        model = onnx.load(path)
        onnx.checker.check_model(model, full_check=True)
    except Exception as e:  # DecodeError, ValidationError, OSError: all mean the file is unusable
        text = str(e).strip() or "(no message)"
        fail(2, "checker: FAILED on %s: %s: %s" % (path, type(e).__name__, text))
    opsets = ",".join("%s:%d" % (o.domain or "ai.onnx", o.version) for o in model.opset_import)
    say("checker: ok (%s, ir_version %d, opset %s)" % (path, model.ir_version, opsets))
    return model


def _clip(i, a):
    x = i[0]
    if len(i) > 1 and i[1] is not None:
        x = np.maximum(x, i[1])
    if len(i) > 2 and i[2] is not None:
        x = np.minimum(x, i[2])
    return x


def _gemm(i, a):
    x = i[0].T if a.get("transA", 0) else i[0]
    w = i[1].T if a.get("transB", 0) else i[1]
    y = np.float32(a.get("alpha", 1.0)) * np.matmul(x, w)
    if len(i) > 2 and i[2] is not None:
        y = y + np.float32(a.get("beta", 1.0)) * i[2]
    return y


OPS = {
    "Add": lambda i, a: i[0] + i[1],
    "Sub": lambda i, a: i[0] - i[1],
    "Mul": lambda i, a: i[0] * i[1],
    "Div": lambda i, a: i[0] / i[1],
    "MatMul": lambda i, a: np.matmul(i[0], i[1]),
    "Gemm": _gemm,
    "Tanh": lambda i, a: np.tanh(i[0]),
    "Relu": lambda i, a: np.maximum(i[0], np.zeros((), i[0].dtype)),
    "Clip": _clip,
    "Max": lambda i, a: functools.reduce(np.maximum, i),
    "Min": lambda i, a: functools.reduce(np.minimum, i),
    "Concat": lambda i, a: np.concatenate(i, axis=a["axis"]),
    "Gather": lambda i, a: np.take(i[0], i[1], axis=a.get("axis", 0)),
    "Identity": lambda i, a: i[0],
}


def evaluate(model, feeds):
    env = {t.name: numpy_helper.to_array(t) for t in model.graph.initializer}
    env.update(feeds)
    for node in model.graph.node:
        op = OPS.get(node.op_type) if node.domain in ("", "ai.onnx") else None
        if op is None:
            fail(4, "node %s: operator %s:%s is not one this script interprets (%s)"
                 % (node.name, node.domain or "ai.onnx", node.op_type, ", ".join(sorted(OPS))))
        args = [env[n] if n else None for n in node.input]
        attrs = {a.name: helper.get_attribute_value(a) for a in node.attribute}
        env[node.output[0]] = np.asarray(op(args, attrs))
    return {o.name: env[o.name] for o in model.graph.output}


def width(value_info):
    return value_info.type.tensor_type.shape.dim[1].dim_value


def read_csv(path):
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except OSError as e:
        fail(4, "cannot read %s: %s" % (path, e.strerror))
    if not rows:
        fail(4, "%s is empty: it needs a header line of column names" % path)
    header = [h.strip() for h in rows[0]]
    values = []
    for n, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            fail(4, "%s row %d: %d fields, the header has %d" % (path, n, len(r), len(header)))
        try:
            values.append([float(c) for c in r])
        except ValueError as e:
            fail(4, "%s row %d: %s" % (path, n, e))
    data = np.array(values, dtype=np.float64).reshape(len(values), len(header))
    return header, {h: j for j, h in enumerate(header)}, data


def block(path, columns, data, name, k, required):
    names = ["%s_%d" % (name, j) for j in range(k)]
    missing = [c for c in names if c not in columns]
    if missing and required:
        fail(4, "%s has no column %s for the model's input %s (%d columns %s_0 .. %s_%d)"
             % (path, missing[0], name, k, name, name, k - 1))
    if missing:
        return None
    return data[:, [columns[c] for c in names]]


def feeds_of(model, path):
    header, columns, data = read_csv(path)
    feeds = {v.name: block(path, columns, data, v.name, width(v), True).astype(np.float32)
             for v in model.graph.input}
    return header, columns, data, feeds


def run_inputs(model, path, out):
    header, columns, data, feeds = feeds_of(model, path)
    outs = evaluate(model, feeds)
    names = ["%s_%d" % (o.name, j) for o in model.graph.output for j in range(width(o))]
    stream = open(out, "w", newline="") if out else sys.stdout
    w = csv.writer(stream, lineterminator="\n")
    w.writerow(names)
    for row in range(data.shape[0]):
        w.writerow(["%.9g" % float(outs[o.name][row, j]) for o in model.graph.output for j in range(width(o))])
    if out:
        stream.close()
        say("wrote %d rows of %s to %s" % (data.shape[0], ", ".join(o.name for o in model.graph.output), out))


def compare(model, path, tolerance):
    header, columns, data, feeds = feeds_of(model, path)
    outs = evaluate(model, feeds)
    known = set()
    for v in list(model.graph.input) + list(model.graph.output):
        known.update("%s_%d" % (v.name, j) for j in range(width(v)))
    for h in header:
        if h not in known:
            print("ignored column %s: not a column of the model's inputs or outputs" % h)
    worst, compared = 0.0, []
    for o in model.graph.output:
        expected = block(path, columns, data, o.name, width(o), False)
        if expected is None:
            print("output %s: no expected columns %s_0 .., not compared" % (o.name, o.name))
            continue
        d = np.abs(outs[o.name].astype(np.float64) - expected)
        m = math.inf if np.isnan(d).any() else (float(np.max(d)) if d.size else 0.0)
        print("max_abs_difference %s: %r" % (o.name, m))
        worst = max(worst, m)
        compared.append(o.name)
    if not compared:
        fail(4, "%s holds no expected output (columns %s)"
             % (path, ", ".join(o.name + "_0 .." for o in model.graph.output)))
    print("samples: %d" % data.shape[0])
    print("max_abs_difference: %r" % worst)
    if not worst <= tolerance:
        print("FAILED: above the tolerance %g" % tolerance)
        sys.exit(1)
    print("ok: within the tolerance %g" % tolerance)


def main():
    p = argparse.ArgumentParser(description="Checks and runs " + MODEL_FILE + " (aidrl export).")
    p.add_argument("--model", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), MODEL_FILE))
    g = p.add_mutually_exclusive_group()
    g.add_argument("--inputs", metavar="CSV", help="evaluate the model on each row")
    g.add_argument("--compare", metavar="CSV", help="evaluate and compare with the expected outputs")
    p.add_argument("--out", metavar="CSV", help="with --inputs: the output file (default: standard output)")
    p.add_argument("--tolerance", type=float, default=1e-5, help="with --compare (default 1e-5)")
    try:
        a = p.parse_args()
    except SystemExit as e:
        sys.exit(0 if e.code == 0 else 4)
    model = load_checked(a.model)
    if a.inputs:
        run_inputs(model, a.inputs, a.out)
    elif a.compare:
        compare(model, a.compare, a.tolerance)


if __name__ == "__main__":
    try:
        main()
    except Exception as e:  # an uncaught error would exit 1, which means "above the tolerance"
        fail(4, "error: %s: %s" % (type(e).__name__, e))
)PY";

/// The script for the export name (it looks for <name>.onnx beside itself).
inline std::string onnx_check_script(const std::string &name) {
  std::string text = kOnnxCheckScriptText;
  const std::string key = "@NAME@";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + name.size()))
    text.replace(at, key.size(), name);
  return text;
}

}  // namespace aidrl
