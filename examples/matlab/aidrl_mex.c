/*
 * aidrl_mex: one MEX gateway over the aidrl C API (aidrl.h), for MATLAB's
 * `mex` and Octave's `mkoctfile --mex` alike. The first argument is a
 * command; handles are uint64 scalars. Every failing call raises an error
 * with identifier aidrl:<command> and the library's aidrl_errmsg text, so
 * MATLAB's try/catch and lasterror work as for any built-in.
 *
 *   h = aidrl_mex('open', manifest_path)
 *   h = aidrl_mex('open_text', manifest_text, base_dir)
 *   p = aidrl_mex('train', h, max_steps)      % struct: status, steps_done, steps, ...
 *   p = aidrl_mex('progress', h)
 *   aidrl_mex('stop', h)
 *   e = aidrl_mex('evaluate', h)              % struct: mean_return, std_return, ..., per output too
 *   u = aidrl_mex('step', h, x, y, r)         % one control step
 *   aidrl_mex('reset', h)
 *   aidrl_mex('save', h, path)   aidrl_mex('load', h, path)
 *   s = aidrl_mex('sizes', h)                 % struct: n_state, n_output, n_input, sample_time_s
 *   g = aidrl_mex('signals', h)               % struct: output_names, output_units, ... (cell arrays)
 *   m = aidrl_mex('log', h)                   % cell array of 'level: text' lines, oldest first
 *   v = aidrl_mex('version')
 *   aidrl_mex('close', h)
 *
 * Figure names carry no unit (mean_abs_error): the figures are in the
 * plant's units, which 'signals' returns.
 *
 * Written in the C MEX API only (Octave has no C++ MEX API) and with
 * mxGetPr/mxGetData, which both MATLAB APIs and Octave provide. Sessions
 * still open when the MEX file is cleared are closed by mexAtExit.
 */
#include "mex.h"

#include <aidrl/aidrl.h>

#include <stdio.h>
#include <string.h>

#define MAX_OPEN 256

static uint64_t open_handles[MAX_OPEN];
static int at_exit_registered = 0;

static void close_all(void) {
  int i;
  for (i = 0; i < MAX_OPEN; ++i) {
    if (open_handles[i] != 0) aidrl_close(open_handles[i]);
    open_handles[i] = 0;
  }
}

static void remember(uint64_t h) {
  int i;
  for (i = 0; i < MAX_OPEN; ++i)
    if (open_handles[i] == 0) {
      open_handles[i] = h;
      return;
    }
}

static void forget(uint64_t h) {
  int i;
  for (i = 0; i < MAX_OPEN; ++i)
    if (open_handles[i] == h) open_handles[i] = 0;
}

/* Raises the MATLAB error for a failed call: "aidrl:<cmd>", status text and
 * the library's message. */
static void fail(const char *cmd, uint64_t h, int32_t status) {
  char msg[2048], id[64];
  aidrl_errmsg(h, msg, sizeof msg, NULL);
  snprintf(id, sizeof id, "aidrl:%s", cmd);
  mexErrMsgIdAndTxt(id, "%s: %s", aidrl_status_text(status), msg);
}

static void check(const char *cmd, uint64_t h, int32_t status) {
  if (status < 0) fail(cmd, h, status);
}

static void usage(const char *cmd, const char *text) {
  char id[64];
  snprintf(id, sizeof id, "aidrl:%s", cmd);
  mexErrMsgIdAndTxt(id, "usage: %s", text);
}

/* A string argument into buf (MATLAB char arrays are UTF-16; mxArrayToString
 * would allocate, a fixed buffer keeps the error paths leak-free). */
static void get_string(const mxArray *a, char *buf, size_t cap, const char *cmd, const char *what) {
  if (!mxIsChar(a) || mxGetString(a, buf, (mwSize)cap) != 0) {
    char id[64];
    snprintf(id, sizeof id, "aidrl:%s", cmd);
    mexErrMsgIdAndTxt(id, "%s must be a character vector shorter than %u characters", what, (unsigned)cap);
  }
}

static uint64_t get_handle(const mxArray *a, const char *cmd) {
  if (mxGetNumberOfElements(a) != 1 || mxIsComplex(a))
    usage(cmd, "the handle must be a scalar from aidrl_open");
  if (mxIsUint64(a)) return *(const uint64_t *)mxGetData(a);
  if (mxIsDouble(a)) return (uint64_t)mxGetScalar(a);
  usage(cmd, "the handle must be a uint64 scalar from aidrl_open");
  return 0;
}

static mxArray *handle_value(uint64_t h) {
  mxArray *a = mxCreateNumericMatrix(1, 1, mxUINT64_CLASS, mxREAL);
  *(uint64_t *)mxGetData(a) = h;
  return a;
}

/* A real double vector of exactly n elements. */
static const double *get_vector(const mxArray *a, uint32_t n, const char *cmd, const char *what) {
  if (!mxIsDouble(a) || mxIsComplex(a) || mxGetNumberOfElements(a) != n) {
    char id[64];
    snprintf(id, sizeof id, "aidrl:%s", cmd);
    mexErrMsgIdAndTxt(id, "%s must be a real double vector of %u element(s)", what, (unsigned)n);
  }
  return mxGetPr(a);
}

static void set_field(mxArray *s, const char *name, double v) {
  mxSetField(s, 0, name, mxCreateDoubleScalar(v));
}

static mxArray *progress_struct(uint64_t h) {
  static const char *names[] = {"steps",          "total_steps",      "updates",
                                "has_evaluation", "last_mean_return", "last_mean_abs_error"};
  uint64_t steps = 0, total = 0, updates = 0;
  int32_t has_eval = 0;
  double mr = 0.0, mae = 0.0;
  mxArray *s;
  check("progress", h, aidrl_progress(h, &steps, &total, &updates, &has_eval, &mr, &mae));
  s = mxCreateStructMatrix(1, 1, 6, names);
  set_field(s, "steps", (double)steps);
  set_field(s, "total_steps", (double)total);
  set_field(s, "updates", (double)updates);
  set_field(s, "has_evaluation", (double)has_eval);
  set_field(s, "last_mean_return", mr);
  set_field(s, "last_mean_abs_error", mae);
  return s;
}

static void cmd_train(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  uint64_t h, done = 0;
  double max_steps;
  int32_t st;
  mxArray *p;
  if (nrhs != 3) usage("train", "p = aidrl_mex('train', h, max_steps)");
  h = get_handle(prhs[1], "train");
  max_steps = mxGetScalar(prhs[2]);
  if (!(max_steps >= 0.0)) usage("train", "max_steps must be >= 0");
  st = aidrl_train(h, (uint64_t)max_steps, &done);
  check("train", h, st);
  if (nlhs < 1) return;
  p = progress_struct(h);
  mxAddField(p, "status");
  mxAddField(p, "steps_done");
  mxAddField(p, "done");
  mxAddField(p, "stopped");
  set_field(p, "status", (double)st);
  set_field(p, "steps_done", (double)done);
  set_field(p, "done", st == AIDRL_DONE ? 1.0 : 0.0);
  set_field(p, "stopped", st == AIDRL_STOPPED ? 1.0 : 0.0);
  plhs[0] = p;
}

static void cmd_evaluate(mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  static const char *names[] = {
      "mean_return", "std_return",      "mean_abs_error",        "std_abs_error",
      "returns",     "mean_abs_errors", "output_mean_abs_error", "output_std_abs_error"};
  uint64_t h;
  double mr, sr, ma, sa;
  uint32_t n = 0, ny = 0;
  mxArray *s, *ret, *mae, *out_mean, *out_std;
  if (nrhs != 2) usage("evaluate", "e = aidrl_mex('evaluate', h)");
  h = get_handle(prhs[1], "evaluate");
  check("evaluate", h, aidrl_evaluate(h, &mr, &sr, &ma, &sa));
  check("evaluate", h, aidrl_evaluation_episodes(h, NULL, NULL, 0, &n));
  ret = mxCreateDoubleMatrix(n, 1, mxREAL);
  mae = mxCreateDoubleMatrix(n, 1, mxREAL);
  check("evaluate", h, aidrl_evaluation_episodes(h, mxGetPr(ret), mxGetPr(mae), n, &n));
  /* Each output's own figures, in its unit (one row per output). */
  check("evaluate", h, aidrl_evaluation_outputs(h, NULL, NULL, 0, &ny));
  out_mean = mxCreateDoubleMatrix(ny, 1, mxREAL);
  out_std = mxCreateDoubleMatrix(ny, 1, mxREAL);
  check("evaluate", h, aidrl_evaluation_outputs(h, mxGetPr(out_mean), mxGetPr(out_std), ny, &ny));
  s = mxCreateStructMatrix(1, 1, 8, names);
  set_field(s, "mean_return", mr);
  set_field(s, "std_return", sr);
  set_field(s, "mean_abs_error", ma);
  set_field(s, "std_abs_error", sa);
  mxSetField(s, 0, "returns", ret);
  mxSetField(s, 0, "mean_abs_errors", mae);
  mxSetField(s, 0, "output_mean_abs_error", out_mean);
  mxSetField(s, 0, "output_std_abs_error", out_std);
  plhs[0] = s;
}

/* The names (unit = 0) or units (unit = 1) of one signal vector of n
 * entries, as a column cell array of strings. mxMalloc'd text is freed by
 * MATLAB if an error unwinds past it. */
static mxArray *signal_texts(uint64_t h, int32_t signal, uint32_t n, int unit) {
  mxArray *cell = mxCreateCellMatrix((mwSize)n, 1);
  uint32_t i;
  for (i = 0; i < n; ++i) {
    uint32_t needed = 0;
    char *text;
    check("signals", h,
          unit ? aidrl_signal_unit(h, signal, i, NULL, 0, &needed)
               : aidrl_signal_name(h, signal, i, NULL, 0, &needed));
    text = (char *)mxMalloc((size_t)needed + 1);
    check("signals", h,
          unit ? aidrl_signal_unit(h, signal, i, text, needed + 1, NULL)
               : aidrl_signal_name(h, signal, i, text, needed + 1, NULL));
    mxSetCell(cell, (mwIndex)i, mxCreateString(text));
    mxFree(text);
  }
  return cell;
}

static void cmd_signals(mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  static const char *names[] = {"state_names",  "state_units", "output_names",
                                "output_units", "input_names", "input_units"};
  uint64_t h;
  uint32_t nx = 0, ny = 0, nu = 0;
  mxArray *s;
  if (nrhs != 2) usage("signals", "g = aidrl_mex('signals', h)");
  h = get_handle(prhs[1], "signals");
  check("signals", h, aidrl_sizes(h, &nx, &ny, &nu));
  s = mxCreateStructMatrix(1, 1, 6, names);
  mxSetField(s, 0, "state_names", signal_texts(h, AIDRL_SIGNAL_STATE, nx, 0));
  mxSetField(s, 0, "state_units", signal_texts(h, AIDRL_SIGNAL_STATE, nx, 1));
  mxSetField(s, 0, "output_names", signal_texts(h, AIDRL_SIGNAL_OUTPUT, ny, 0));
  mxSetField(s, 0, "output_units", signal_texts(h, AIDRL_SIGNAL_OUTPUT, ny, 1));
  mxSetField(s, 0, "input_names", signal_texts(h, AIDRL_SIGNAL_INPUT, nu, 0));
  mxSetField(s, 0, "input_units", signal_texts(h, AIDRL_SIGNAL_INPUT, nu, 1));
  plhs[0] = s;
}

static void cmd_step(mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  uint64_t h;
  uint32_t nx = 0, ny = 0, nu = 0;
  const double *x, *y, *r;
  mxArray *u;
  if (nrhs != 5) usage("step", "u = aidrl_mex('step', h, x, y, r)");
  h = get_handle(prhs[1], "step");
  check("step", h, aidrl_sizes(h, &nx, &ny, &nu));
  x = get_vector(prhs[2], nx, "step", "x (the state)");
  y = get_vector(prhs[3], ny, "step", "y (the output)");
  r = get_vector(prhs[4], ny, "step", "r (the set point)");
  u = mxCreateDoubleMatrix(nu, 1, mxREAL);
  check("step", h, aidrl_control_step(h, x, nx, y, ny, r, ny, mxGetPr(u), nu));
  plhs[0] = u;
}

static void cmd_sizes(mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  static const char *names[] = {"n_state", "n_output", "n_input", "sample_time_s"};
  uint64_t h;
  uint32_t nx = 0, ny = 0, nu = 0;
  double ts = 0.0;
  mxArray *s;
  if (nrhs != 2) usage("sizes", "s = aidrl_mex('sizes', h)");
  h = get_handle(prhs[1], "sizes");
  check("sizes", h, aidrl_sizes(h, &nx, &ny, &nu));
  check("sizes", h, aidrl_sample_time(h, &ts));
  s = mxCreateStructMatrix(1, 1, 4, names);
  set_field(s, "n_state", nx);
  set_field(s, "n_output", ny);
  set_field(s, "n_input", nu);
  set_field(s, "sample_time_s", ts);
  plhs[0] = s;
}

static void cmd_log(mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  static const char *level_names[] = {"debug", "info", "warning", "error"};
  /* At most the queue's capacity (256) plus the dropped-messages note. */
  mxArray *lines[300];
  char text[1024], line[1100];
  uint64_t h;
  int32_t level = 0;
  mwIndex i, n = 0;
  mxArray *cell;
  if (nrhs != 2) usage("log", "m = aidrl_mex('log', h)");
  h = get_handle(prhs[1], "log");
  check("log", h, aidrl_progress(h, NULL, NULL, NULL, NULL, NULL, NULL)); /* a stale handle raises here */
  while (n < 300) {
    /* Any-thread call that cannot fail for an open handle: no error path
     * between here and the cell, so the strings cannot leak. */
    const int32_t st = aidrl_log_pop(h, &level, text, sizeof text, NULL);
    if (st == AIDRL_EMPTY || st < 0) break;
    snprintf(line, sizeof line, "%s: %s", level >= 0 && level <= 3 ? level_names[level] : "log", text);
    lines[n++] = mxCreateString(line);
  }
  cell = mxCreateCellMatrix((mwSize)n, 1);
  for (i = 0; i < n; ++i) mxSetCell(cell, i, lines[i]);
  plhs[0] = cell;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  char cmd[32], a[4096], b[4096];
  uint64_t h = 0;
  if (!at_exit_registered) {
    mexAtExit(close_all);
    at_exit_registered = 1;
  }
  if (nrhs < 1) usage("args", "aidrl_mex(command, ...); see aidrl_mex.c for the commands");
  get_string(prhs[0], cmd, sizeof cmd, "args", "the command");

  if (strcmp(cmd, "open") == 0) {
    if (nrhs != 2) usage(cmd, "h = aidrl_mex('open', manifest_path)");
    get_string(prhs[1], a, sizeof a, cmd, "the manifest path");
    check(cmd, 0, aidrl_open_file(a, &h));
    remember(h);
    plhs[0] = handle_value(h);
  } else if (strcmp(cmd, "open_text") == 0) {
    /* Manifest text may be long: allocate, and free before any error. */
    char *text;
    int32_t st;
    if (nrhs != 3) usage(cmd, "h = aidrl_mex('open_text', manifest_text, base_dir)");
    get_string(prhs[2], b, sizeof b, cmd, "base_dir");
    if (!mxIsChar(prhs[1])) usage(cmd, "manifest_text must be a character vector");
    text = mxArrayToString(prhs[1]);
    st = aidrl_open_text(text, b, &h);
    mxFree(text);
    check(cmd, 0, st);
    remember(h);
    plhs[0] = handle_value(h);
  } else if (strcmp(cmd, "close") == 0) {
    if (nrhs != 2) usage(cmd, "aidrl_mex('close', h)");
    h = get_handle(prhs[1], cmd);
    check(cmd, h, aidrl_close(h));
    forget(h);
  } else if (strcmp(cmd, "train") == 0) {
    cmd_train(nlhs, plhs, nrhs, prhs);
  } else if (strcmp(cmd, "progress") == 0) {
    if (nrhs != 2) usage(cmd, "p = aidrl_mex('progress', h)");
    plhs[0] = progress_struct(get_handle(prhs[1], cmd));
  } else if (strcmp(cmd, "stop") == 0) {
    if (nrhs != 2) usage(cmd, "aidrl_mex('stop', h)");
    h = get_handle(prhs[1], cmd);
    check(cmd, h, aidrl_request_stop(h));
  } else if (strcmp(cmd, "evaluate") == 0) {
    cmd_evaluate(plhs, nrhs, prhs);
  } else if (strcmp(cmd, "step") == 0) {
    cmd_step(plhs, nrhs, prhs);
  } else if (strcmp(cmd, "reset") == 0) {
    if (nrhs != 2) usage(cmd, "aidrl_mex('reset', h)");
    h = get_handle(prhs[1], cmd);
    check(cmd, h, aidrl_reset(h));
  } else if (strcmp(cmd, "save") == 0 || strcmp(cmd, "load") == 0) {
    const int save = cmd[0] == 's';
    if (nrhs != 3) usage(cmd, save ? "aidrl_mex('save', h, path)" : "aidrl_mex('load', h, path)");
    h = get_handle(prhs[1], cmd);
    get_string(prhs[2], a, sizeof a, cmd, "the checkpoint path");
    check(cmd, h, save ? aidrl_save(h, a) : aidrl_load(h, a));
  } else if (strcmp(cmd, "sizes") == 0) {
    cmd_sizes(plhs, nrhs, prhs);
  } else if (strcmp(cmd, "signals") == 0) {
    cmd_signals(plhs, nrhs, prhs);
  } else if (strcmp(cmd, "log") == 0) {
    cmd_log(plhs, nrhs, prhs);
  } else if (strcmp(cmd, "version") == 0) {
    uint32_t major = 0, minor = 0, patch = 0;
    aidrl_version(&major, &minor, &patch);
    snprintf(a, sizeof a, "%u.%u.%u", major, minor, patch);
    plhs[0] = mxCreateString(a);
  } else {
    mexErrMsgIdAndTxt("aidrl:args",
                      "unknown command '%s' (open, open_text, train, progress, stop, evaluate, "
                      "step, reset, save, load, sizes, signals, log, version, close)",
                      cmd);
  }
}
