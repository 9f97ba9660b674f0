/*
 * aidrl_mex: one MEX gateway over the aidrl C API (aidrl.h), for MATLAB's
 * `mex` and Octave's `mkoctfile --mex` alike. The first argument is a
 * command; handles are uint64 scalars.
 *
 *   h = aidrl_mex('open', manifest_path)
 *   h = aidrl_mex('open', manifest_text, base_dir)   (also 'open_text')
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
 * Every argument is checked before the library sees it (class, real, full
 * rather than sparse, size, value, and the number of inputs and outputs),
 * because the mx* accessors do not: mxGetPr of a sparse matrix is its list
 * of nonzeros, and mxGetScalar of 'abc' is 97. Errors carry identifiers:
 *
 *   aidrl:argumentCount   too few or too many inputs (the usage is in the message)
 *   aidrl:outputCount     more outputs asked for than the command returns
 *   aidrl:badArgument     an argument of the wrong class, shape or value
 *   aidrl:unknownCommand  the first argument names no command
 *   aidrl:<command>       the library refused the call (status text and aidrl_errmsg)
 *
 * Messages name the function as the user called it (the .m wrapper, e.g.
 * aidrl_step, or aidrl_mex('sizes') for the commands without one), the
 * argument, what it must be and what was given: "aidrl_step: x (the state)
 * must be a real full double vector of 2 elements; got a 2x1 sparse double".
 *
 * Written in the C MEX API only (Octave has no C++ MEX API) and with
 * mxGetPr/mxGetData, which both MATLAB APIs and Octave provide. Sessions
 * still open when the MEX file is cleared are closed by mexAtExit.
 */
#include "mex.h"

#include <aidrl/aidrl.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define MAX_OPEN 256
#define PATH_CAP 4096
/* Whole numbers a double holds exactly: the bound on handles and steps given as doubles. */
#define EXACT_MAX 9007199254740992.0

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

/* ------------------------------------------------------------ commands and errors */

typedef struct Command Command;
/* in: the arguments after the command word; nin of them. */
typedef void (*Handler)(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]);

struct Command {
  const char *name;  /* aidrl_mex's first argument */
  const char *shown; /* how messages name it: its .m wrapper, or aidrl_mex('name') */
  const char *usage; /* the call with its argument names */
  int min_in;        /* arguments after the command */
  int max_in;
  int max_out;
  Handler run;
};

/* Raises the error for a failed library call: "aidrl:<command>", status text
 * and the library's message. */
static void fail(const Command *c, uint64_t h, int32_t status) {
  char msg[2048], id[64];
  aidrl_errmsg(h, msg, sizeof msg, NULL);
  snprintf(id, sizeof id, "aidrl:%s", c->name);
  mexErrMsgIdAndTxt(id, "%s: %s", aidrl_status_text(status), msg);
}

static void check(const Command *c, uint64_t h, int32_t status) {
  if (status < 0) fail(c, h, status);
}

/* "a 2x1 sparse double", "an empty 0x0 double", "a 1x3 char". */
static void describe(const mxArray *a, char *buf, size_t cap) {
  char dims[96];
  size_t n = 0;
  mwSize i;
  const mwSize nd = mxGetNumberOfDimensions(a);
  const mwSize *d = mxGetDimensions(a);
  dims[0] = '\0';
  for (i = 0; i < nd && n + 24 < sizeof dims; ++i)
    n += (size_t)snprintf(dims + n, sizeof dims - n, i ? "x%lu" : "%lu", (unsigned long)d[i]);
  snprintf(buf, cap, "%s %s%s%s %s", mxIsEmpty(a) ? "an empty" : "a", dims, mxIsSparse(a) ? " sparse" : "",
           mxIsComplex(a) ? " complex" : "", mxGetClassName(a));
}

/* The shortest %g text that reads back to v ("1.5", "-5", "NaN"). */
static void format_number(double v, char *buf, size_t cap) {
  int prec;
  if (v != v) {
    snprintf(buf, cap, "NaN");
    return;
  }
  if (isinf(v)) {
    snprintf(buf, cap, v > 0 ? "Inf" : "-Inf");
    return;
  }
  for (prec = 1; prec <= 17; ++prec) {
    snprintf(buf, cap, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) return;
  }
}

static void bad_argument(const Command *c, const char *what, const char *expected, const mxArray *given) {
  char got[160];
  describe(given, got, sizeof got);
  mexErrMsgIdAndTxt("aidrl:badArgument", "%s: %s must be %s; got %s", c->shown, what, expected, got);
}

static void bad_value(const Command *c, const char *what, const char *expected, double given) {
  char got[40];
  format_number(given, got, sizeof got);
  mexErrMsgIdAndTxt("aidrl:badArgument", "%s: %s must be %s; got %s", c->shown, what, expected, got);
}

/* ------------------------------------------------------------ arguments */

static int is_real_full(const mxArray *a) { return !mxIsComplex(a) && !mxIsSparse(a); }

/* A character row vector into buf: non-empty and shorter than cap. (A fixed
 * buffer, not mxArrayToString, keeps the error paths free of allocations.) */
static void get_string(const Command *c, const mxArray *a, char *buf, size_t cap, const char *what) {
  char expected[96];
  snprintf(expected, sizeof expected, "a non-empty character vector of at most %u characters",
           (unsigned)(cap - 1));
  if (!mxIsChar(a) || mxGetM(a) != 1 || mxGetNumberOfDimensions(a) != 2 || mxGetN(a) == 0 ||
      mxGetN(a) >= cap || mxGetString(a, buf, (mwSize)cap) != 0)
    bad_argument(c, what, expected, a);
}

static uint64_t get_handle(const Command *c, const mxArray *a) {
  static const char *expected = "the uint64 scalar handle aidrl_open returned";
  double v;
  if (mxGetNumberOfElements(a) != 1 || !is_real_full(a) || !(mxIsUint64(a) || mxIsDouble(a)))
    bad_argument(c, "h", expected, a);
  if (mxIsUint64(a)) return *(const uint64_t *)mxGetData(a);
  v = mxGetScalar(a);
  if (!(v >= 0.0 && v <= EXACT_MAX && v == floor(v))) bad_value(c, "h", expected, v);
  return (uint64_t)v;
}

/* A whole number >= 0 given as any real numeric scalar (1000, int32(1000)). */
static uint64_t get_count(const Command *c, const mxArray *a, const char *what) {
  static const char *expected = "a whole number from 0 to 2^53 (a real numeric scalar)";
  double v;
  if (!mxIsNumeric(a) || mxGetNumberOfElements(a) != 1 || !is_real_full(a))
    bad_argument(c, what, expected, a);
  v = mxGetScalar(a);
  if (!(v >= 0.0 && v <= EXACT_MAX && v == floor(v))) bad_value(c, what, expected, v);
  return (uint64_t)v;
}

/* A real, full double vector (row or column) of exactly n elements. */
static const double *get_vector(const Command *c, const mxArray *a, uint32_t n, const char *what) {
  char expected[96];
  const int vector = mxGetNumberOfDimensions(a) == 2 && (mxGetM(a) == 1 || mxGetN(a) == 1);
  if (!mxIsDouble(a) || !is_real_full(a) || !vector || mxGetNumberOfElements(a) != n) {
    snprintf(expected, sizeof expected, "a real full double vector of %u element%s", (unsigned)n,
             n == 1 ? "" : "s");
    bad_argument(c, what, expected, a);
  }
  return mxGetPr(a);
}

static mxArray *handle_value(uint64_t h) {
  mxArray *a = mxCreateNumericMatrix(1, 1, mxUINT64_CLASS, mxREAL);
  *(uint64_t *)mxGetData(a) = h;
  return a;
}

static void set_field(mxArray *s, const char *name, double v) {
  mxSetField(s, 0, name, mxCreateDoubleScalar(v));
}

/* ------------------------------------------------------------ the commands */

static mxArray *progress_struct(const Command *c, uint64_t h) {
  static const char *names[] = {"steps",          "total_steps",      "updates",
                                "has_evaluation", "last_mean_return", "last_mean_abs_error"};
  uint64_t steps = 0, total = 0, updates = 0;
  int32_t has_eval = 0;
  double mr = 0.0, mae = 0.0;
  mxArray *s;
  check(c, h, aidrl_progress(h, &steps, &total, &updates, &has_eval, &mr, &mae));
  s = mxCreateStructMatrix(1, 1, 6, names);
  set_field(s, "steps", (double)steps);
  set_field(s, "total_steps", (double)total);
  set_field(s, "updates", (double)updates);
  set_field(s, "has_evaluation", (double)has_eval);
  set_field(s, "last_mean_return", mr);
  set_field(s, "last_mean_abs_error", mae);
  return s;
}

static void cmd_open(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  char path[PATH_CAP];
  uint64_t h = 0;
  (void)nlhs;
  if (nin == 1) {
    get_string(c, in[0], path, sizeof path, "path (the manifest file)");
    check(c, 0, aidrl_open_file(path, &h));
  } else {
    /* Manifest text may be long: checked, then allocated, and freed before any error. */
    char *text;
    int32_t st;
    get_string(c, in[1], path, sizeof path, "base_dir (the folder relative paths start from)");
    if (!mxIsChar(in[0]) || mxGetM(in[0]) != 1 || mxGetNumberOfDimensions(in[0]) != 2 || mxGetN(in[0]) == 0)
      bad_argument(c, "text (the manifest)", "a non-empty character vector", in[0]);
    text = mxArrayToString(in[0]);
    st = aidrl_open_text(text, path, &h);
    mxFree(text);
    check(c, 0, st);
  }
  remember(h);
  plhs[0] = handle_value(h);
}

static void cmd_close(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  const uint64_t h = get_handle(c, in[0]);
  (void)nlhs, (void)plhs, (void)nin;
  check(c, h, aidrl_close(h));
  forget(h);
}

static void cmd_train(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  const uint64_t h = get_handle(c, in[0]);
  const uint64_t max_steps = get_count(c, in[1], "max_steps");
  uint64_t done = 0;
  int32_t st;
  mxArray *p;
  (void)nin;
  st = aidrl_train(h, max_steps, &done);
  check(c, h, st);
  if (nlhs < 1) return;
  p = progress_struct(c, h);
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

static void cmd_progress(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  (void)nlhs, (void)nin;
  plhs[0] = progress_struct(c, get_handle(c, in[0]));
}

static void cmd_stop(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  const uint64_t h = get_handle(c, in[0]);
  (void)nlhs, (void)plhs, (void)nin;
  check(c, h, aidrl_request_stop(h));
}

static void cmd_reset(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  const uint64_t h = get_handle(c, in[0]);
  (void)nlhs, (void)plhs, (void)nin;
  check(c, h, aidrl_reset(h));
}

static void cmd_save_load(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  const uint64_t h = get_handle(c, in[0]);
  char path[PATH_CAP];
  (void)nlhs, (void)plhs, (void)nin;
  get_string(c, in[1], path, sizeof path, "path (the checkpoint file)");
  check(c, h, c->name[0] == 's' ? aidrl_save(h, path) : aidrl_load(h, path));
}

static void cmd_evaluate(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  static const char *names[] = {
      "mean_return", "std_return",      "mean_abs_error",        "std_abs_error",
      "returns",     "mean_abs_errors", "output_mean_abs_error", "output_std_abs_error"};
  const uint64_t h = get_handle(c, in[0]);
  double mr, sr, ma, sa;
  uint32_t n = 0, ny = 0;
  mxArray *s, *ret, *mae, *out_mean, *out_std;
  (void)nlhs, (void)nin;
  check(c, h, aidrl_evaluate(h, &mr, &sr, &ma, &sa));
  check(c, h, aidrl_evaluation_episodes(h, NULL, NULL, 0, &n));
  ret = mxCreateDoubleMatrix(n, 1, mxREAL);
  mae = mxCreateDoubleMatrix(n, 1, mxREAL);
  check(c, h, aidrl_evaluation_episodes(h, mxGetPr(ret), mxGetPr(mae), n, &n));
  /* Each output's own figures, in its unit (one row per output). */
  check(c, h, aidrl_evaluation_outputs(h, NULL, NULL, 0, &ny));
  out_mean = mxCreateDoubleMatrix(ny, 1, mxREAL);
  out_std = mxCreateDoubleMatrix(ny, 1, mxREAL);
  check(c, h, aidrl_evaluation_outputs(h, mxGetPr(out_mean), mxGetPr(out_std), ny, &ny));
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
static mxArray *signal_texts(const Command *c, uint64_t h, int32_t signal, uint32_t n, int unit) {
  mxArray *cell = mxCreateCellMatrix((mwSize)n, 1);
  uint32_t i;
  for (i = 0; i < n; ++i) {
    uint32_t needed = 0;
    char *text;
    check(c, h,
          unit ? aidrl_signal_unit(h, signal, i, NULL, 0, &needed)
               : aidrl_signal_name(h, signal, i, NULL, 0, &needed));
    text = (char *)mxMalloc((size_t)needed + 1);
    check(c, h,
          unit ? aidrl_signal_unit(h, signal, i, text, needed + 1, NULL)
               : aidrl_signal_name(h, signal, i, text, needed + 1, NULL));
    mxSetCell(cell, (mwIndex)i, mxCreateString(text));
    mxFree(text);
  }
  return cell;
}

static void cmd_signals(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  static const char *names[] = {"state_names",  "state_units", "output_names",
                                "output_units", "input_names", "input_units"};
  const uint64_t h = get_handle(c, in[0]);
  uint32_t nx = 0, ny = 0, nu = 0;
  mxArray *s;
  (void)nlhs, (void)nin;
  check(c, h, aidrl_sizes(h, &nx, &ny, &nu));
  s = mxCreateStructMatrix(1, 1, 6, names);
  mxSetField(s, 0, "state_names", signal_texts(c, h, AIDRL_SIGNAL_STATE, nx, 0));
  mxSetField(s, 0, "state_units", signal_texts(c, h, AIDRL_SIGNAL_STATE, nx, 1));
  mxSetField(s, 0, "output_names", signal_texts(c, h, AIDRL_SIGNAL_OUTPUT, ny, 0));
  mxSetField(s, 0, "output_units", signal_texts(c, h, AIDRL_SIGNAL_OUTPUT, ny, 1));
  mxSetField(s, 0, "input_names", signal_texts(c, h, AIDRL_SIGNAL_INPUT, nu, 0));
  mxSetField(s, 0, "input_units", signal_texts(c, h, AIDRL_SIGNAL_INPUT, nu, 1));
  plhs[0] = s;
}

static void cmd_step(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  const uint64_t h = get_handle(c, in[0]);
  uint32_t nx = 0, ny = 0, nu = 0;
  const double *x, *y, *r;
  mxArray *u;
  (void)nlhs, (void)nin;
  check(c, h, aidrl_sizes(h, &nx, &ny, &nu));
  x = get_vector(c, in[1], nx, "x (the state)");
  y = get_vector(c, in[2], ny, "y (the output)");
  r = get_vector(c, in[3], ny, "r (the set point)");
  u = mxCreateDoubleMatrix(nu, 1, mxREAL);
  check(c, h, aidrl_control_step(h, x, nx, y, ny, r, ny, mxGetPr(u), nu));
  plhs[0] = u;
}

static void cmd_sizes(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  static const char *names[] = {"n_state", "n_output", "n_input", "sample_time_s"};
  const uint64_t h = get_handle(c, in[0]);
  uint32_t nx = 0, ny = 0, nu = 0;
  double ts = 0.0;
  mxArray *s;
  (void)nlhs, (void)nin;
  check(c, h, aidrl_sizes(h, &nx, &ny, &nu));
  check(c, h, aidrl_sample_time(h, &ts));
  s = mxCreateStructMatrix(1, 1, 4, names);
  set_field(s, "n_state", nx);
  set_field(s, "n_output", ny);
  set_field(s, "n_input", nu);
  set_field(s, "sample_time_s", ts);
  plhs[0] = s;
}

static void cmd_log(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  static const char *level_names[] = {"debug", "info", "warning", "error"};
  /* At most the queue's capacity (256) plus the dropped-messages note. */
  mxArray *lines[300];
  char text[1024], line[1100];
  const uint64_t h = get_handle(c, in[0]);
  int32_t level = 0;
  mwIndex i, n = 0;
  mxArray *cell;
  (void)nlhs, (void)nin;
  check(c, h, aidrl_progress(h, NULL, NULL, NULL, NULL, NULL, NULL)); /* a stale handle raises here */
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

static void cmd_version(const Command *c, int nlhs, mxArray *plhs[], int nin, const mxArray *in[]) {
  char text[64];
  uint32_t major = 0, minor = 0, patch = 0;
  (void)c, (void)nlhs, (void)nin, (void)in;
  aidrl_version(&major, &minor, &patch);
  snprintf(text, sizeof text, "%u.%u.%u", major, minor, patch);
  plhs[0] = mxCreateString(text);
}

static const Command commands[] = {
    {"open", "aidrl_open", "h = aidrl_open(path) or h = aidrl_open(text, base_dir)", 1, 2, 1, cmd_open},
    {"open_text", "aidrl_mex('open_text')", "h = aidrl_mex('open_text', text, base_dir)", 2, 2, 1, cmd_open},
    {"train", "aidrl_train", "p = aidrl_train(h, max_steps)", 2, 2, 1, cmd_train},
    {"progress", "aidrl_mex('progress')", "p = aidrl_mex('progress', h)", 1, 1, 1, cmd_progress},
    {"stop", "aidrl_mex('stop')", "aidrl_mex('stop', h)", 1, 1, 0, cmd_stop},
    {"evaluate", "aidrl_evaluate", "e = aidrl_evaluate(h)", 1, 1, 1, cmd_evaluate},
    {"step", "aidrl_step", "u = aidrl_step(h, x, y, r)", 4, 4, 1, cmd_step},
    {"reset", "aidrl_reset", "aidrl_reset(h)", 1, 1, 0, cmd_reset},
    {"save", "aidrl_save", "aidrl_save(h, path)", 2, 2, 0, cmd_save_load},
    {"load", "aidrl_load", "aidrl_load(h, path)", 2, 2, 0, cmd_save_load},
    {"sizes", "aidrl_mex('sizes')", "s = aidrl_mex('sizes', h)", 1, 1, 1, cmd_sizes},
    {"signals", "aidrl_signals", "g = aidrl_signals(h)", 1, 1, 1, cmd_signals},
    {"log", "aidrl_log", "lines = aidrl_log(h)", 1, 1, 1, cmd_log},
    {"version", "aidrl_mex('version')", "v = aidrl_mex('version')", 0, 0, 1, cmd_version},
    {"close", "aidrl_close", "aidrl_close(h)", 1, 1, 0, cmd_close},
};
#define N_COMMANDS (sizeof commands / sizeof commands[0])

/* Levenshtein distance of two short words (the command names are < 32). */
static size_t edit_distance(const char *a, const char *b) {
  size_t prev[32], cur[32], i, j;
  const size_t na = strlen(a), nb = strlen(b);
  if (na >= 32 || nb >= 32) return 32;
  for (j = 0; j <= nb; ++j) prev[j] = j;
  for (i = 1; i <= na; ++i) {
    cur[0] = i;
    for (j = 1; j <= nb; ++j) {
      size_t best = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      if (prev[j] + 1 < best) best = prev[j] + 1;
      if (cur[j - 1] + 1 < best) best = cur[j - 1] + 1;
      cur[j] = best;
    }
    memcpy(prev, cur, sizeof prev);
  }
  return prev[nb];
}

static void unknown_command(const char *word) {
  char list[256], hint[64] = "";
  size_t i, n = 0, best_d = 3;
  for (i = 0; i < N_COMMANDS; ++i) {
    const size_t d = edit_distance(word, commands[i].name);
    if (n < sizeof list)
      n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", i ? ", " : "", commands[i].name);
    if (d < best_d) {
      best_d = d;
      snprintf(hint, sizeof hint, "did you mean '%s'? ", commands[i].name);
    }
  }
  mexErrMsgIdAndTxt("aidrl:unknownCommand", "aidrl_mex: unknown command '%s'; %s(commands: %s)", word, hint,
                    list);
}

/* The command prhs[0] names; raises for anything else. */
static const Command *find_command(int nrhs, const mxArray *prhs[]) {
  static const Command any = {"args", "aidrl_mex", "aidrl_mex(command, ...)", 0, 0, 0, NULL};
  char word[32];
  size_t i;
  if (nrhs < 1)
    mexErrMsgIdAndTxt("aidrl:argumentCount",
                      "aidrl_mex: expected a command as the first argument, got no arguments; usage: "
                      "aidrl_mex(command, ...), e.g. h = aidrl_mex('open', 'manifest.toml')");
  get_string(&any, prhs[0], word, sizeof word, "the command");
  for (i = 0; i < N_COMMANDS; ++i)
    if (strcmp(word, commands[i].name) == 0) return &commands[i];
  unknown_command(word);
  return NULL;
}

static void check_counts(const Command *c, int nlhs, int nin) {
  if (nin < c->min_in || nin > c->max_in) {
    char expected[48];
    if (c->min_in == c->max_in)
      snprintf(expected, sizeof expected, "%d argument%s", c->min_in, c->min_in == 1 ? "" : "s");
    else
      snprintf(expected, sizeof expected, "%d or %d arguments", c->min_in, c->max_in);
    mexErrMsgIdAndTxt("aidrl:argumentCount", "%s: expected %s, got %d; usage: %s", c->shown, expected, nin,
                      c->usage);
  }
  if (nlhs > c->max_out)
    mexErrMsgIdAndTxt("aidrl:outputCount", "%s: returns %s, but %d output%s asked for; usage: %s", c->shown,
                      c->max_out == 0 ? "nothing" : "one value", nlhs, nlhs == 1 ? " was" : "s were",
                      c->usage);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[]) {
  const Command *c;
  if (!at_exit_registered) {
    mexAtExit(close_all);
    at_exit_registered = 1;
  }
  c = find_command(nrhs, prhs);
  check_counts(c, nlhs, nrhs - 1);
  c->run(c, nlhs, plhs, nrhs - 1, prhs + 1);
}
