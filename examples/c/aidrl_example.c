/*
 * A C99 client of libaidrl (aidrl.h): trains ResidualPPO briefly, evaluates
 * it on the fixed set, then runs a tracking run in a loop this program owns,
 * against its own model of the double tank, asking the library for the
 * input at every sample.
 *
 *   aidrl_example MANIFEST [--steps N] [--slice N] [--save CKPT] [--prior MANIFEST]
 *
 * --prior runs the same tracking loop with a second session (e.g. the P
 * prior alone, examples/p_prior.toml) for comparison. The figures are
 * printed as "key = value" lines, with the keys of `aidrl evaluate --json`
 * (no unit in a key: the unit is the plant's, read with aidrl_signal_unit),
 * so a test can compare them with the CLI.
 */
#include <aidrl/aidrl.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --------------------------------------------------------------------- */
/* The plant, as docs/canonical-task.md writes it: two stacked tanks, pump into the upper. */

#define TANK_C 0.0019 /* outlet area over tank area, both tanks */
#define TANK_G 981.0  /* cm/s^2 */
#define TANK_K 0.12   /* cm/(V*s) */
#define TANK_TS 2.0   /* s, sample period */
#define TANK_SUBSTEPS 10

static void tank_derivative(const double x[2], double u, double dx[2]) {
  /* An RK4 stage may dip below zero: the square roots see max(level, 0). */
  const double q1 = TANK_C * sqrt(2.0 * TANK_G * (x[0] > 0.0 ? x[0] : 0.0));
  const double q2 = TANK_C * sqrt(2.0 * TANK_G * (x[1] > 0.0 ? x[1] : 0.0));
  dx[0] = -q1 + TANK_K * u;
  dx[1] = q1 - q2;
}

/* One sample period: saturate u to [0, 10] V, ten RK4 substeps, clamp the
 * levels at 0 after each. */
static void tank_step(double x[2], double u) {
  const double h = TANK_TS / TANK_SUBSTEPS;
  int s, i;
  u = u < 0.0 ? 0.0 : (u > 10.0 ? 10.0 : u);
  for (s = 0; s < TANK_SUBSTEPS; ++s) {
    double k1[2], k2[2], k3[2], k4[2], t[2];
    tank_derivative(x, u, k1);
    for (i = 0; i < 2; ++i) t[i] = x[i] + 0.5 * h * k1[i];
    tank_derivative(t, u, k2);
    for (i = 0; i < 2; ++i) t[i] = x[i] + 0.5 * h * k2[i];
    tank_derivative(t, u, k3);
    for (i = 0; i < 2; ++i) t[i] = x[i] + h * k3[i];
    tank_derivative(t, u, k4);
    for (i = 0; i < 2; ++i) {
      x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      if (x[i] < 0.0) x[i] = 0.0;
    }
  }
}

/* --------------------------------------------------------------------- */

/* Prints the call, its status and the library's message, and exits. */
static void check(int32_t status, uint64_t h, const char *what) {
  char msg[1024];
  if (status >= 0) return;
  aidrl_errmsg(h, msg, sizeof msg, NULL);
  fprintf(stderr, "aidrl_example: %s failed: %s\n  %s\n", what, aidrl_status_text(status), msg);
  exit(1);
}

static void drain_log(uint64_t h) {
  char msg[512];
  int32_t level = 0;
  while (aidrl_log_pop(h, &level, msg, sizeof msg, NULL) != AIDRL_EMPTY)
    printf("  log[%d] %s\n", (int)level, msg);
}

/* The tracking run of the paper: set points 2, 6, 9, 4, 1 cm, 200 samples
 * each, from empty tanks. Returns the mean |r - y| per sample (cm) and the
 * IAE (cm*s) in *iae. */
static double tracking_run(uint64_t h, double *iae) {
  static const double setpoints[5] = {2.0, 6.0, 9.0, 4.0, 1.0};
  double x[2] = {0.0, 0.0};
  double sum_abs = 0.0;
  int s, t, n = 0;
  check(aidrl_reset(h), h, "aidrl_reset");
  for (s = 0; s < 5; ++s) {
    const double r = setpoints[s];
    for (t = 0; t < 200; ++t) {
      double y = x[1], u = 0.0;
      check(aidrl_control_step(h, x, 2, &y, 1, &r, 1, &u, 1), h, "aidrl_control_step");
      tank_step(x, u);
      sum_abs += fabs(r - x[1]);
      ++n;
    }
  }
  *iae = sum_abs * TANK_TS;
  return sum_abs / n;
}

/* The plant's name and unit of output 0, to print figures in its unit and
 * to check that the session's plant is the one this program models. */
static void output_signal(uint64_t h, char *name, char *unit, uint32_t cap) {
  check(aidrl_signal_name(h, AIDRL_SIGNAL_OUTPUT, 0, name, cap, NULL), h, "aidrl_signal_name");
  check(aidrl_signal_unit(h, AIDRL_SIGNAL_OUTPUT, 0, unit, cap, NULL), h, "aidrl_signal_unit");
}

int main(int argc, char **argv) {
  const char *manifest = NULL, *save = NULL, *prior_manifest = NULL;
  char output_name[32], unit[32];
  unsigned long long steps = 5000, slice = 1000;
  uint32_t major, minor, patch, api_major, api_minor, nx, ny, nu;
  uint64_t h = 0, trained = 0, total = 0, done = 0;
  double mean_return, std_return, mean_abs, std_abs, ts, iae;
  int32_t status = AIDRL_OK;
  int i;

  for (i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc)
      steps = strtoull(argv[++i], NULL, 10);
    else if (strcmp(argv[i], "--slice") == 0 && i + 1 < argc)
      slice = strtoull(argv[++i], NULL, 10);
    else if (strcmp(argv[i], "--save") == 0 && i + 1 < argc)
      save = argv[++i];
    else if (strcmp(argv[i], "--prior") == 0 && i + 1 < argc)
      prior_manifest = argv[++i];
    else if (argv[i][0] != '-' && manifest == NULL)
      manifest = argv[i];
    else {
      fprintf(stderr, "usage: %s MANIFEST [--steps N] [--slice N] [--save CKPT] [--prior MANIFEST]\n",
              argv[0]);
      return 2;
    }
  }
  if (manifest == NULL) manifest = "examples/residual_ppo.toml";

  /* The header one compiled against must match the library one runs with. */
  aidrl_version(&major, &minor, &patch);
  aidrl_api_version(&api_major, &api_minor, NULL, NULL);
  printf("libaidrl %u.%u.%u, C API %u.%u (header %d.%d)\n", major, minor, patch, api_major, api_minor,
         AIDRL_C_API_MAJOR, AIDRL_C_API_MINOR);
  if (api_major != AIDRL_C_API_MAJOR) {
    fprintf(stderr, "aidrl_example: built for C API major %d, the library has %u\n", AIDRL_C_API_MAJOR,
            api_major);
    return 1;
  }

  check(aidrl_open_file(manifest, &h), 0, "aidrl_open_file");
  check(aidrl_sizes(h, &nx, &ny, &nu), h, "aidrl_sizes");
  check(aidrl_sample_time(h, &ts), h, "aidrl_sample_time");
  output_signal(h, output_name, unit, sizeof unit);
  printf("%s: %u states, %u output (%s in %s), %u input, Ts = %g s\n", manifest, nx, ny, output_name, unit,
         nu, ts);
  if (nx != 2 || ny != 1 || nu != 1 || ts != TANK_TS || strcmp(output_name, "x2") != 0 ||
      strcmp(unit, "cm") != 0) {
    fprintf(stderr, "aidrl_example: this program's own plant is the double tank; %s is another plant\n",
            manifest);
    return 1;
  }

  /* Training is a loop of bounded calls; a GUI would stay responsive here. */
  while (trained < steps) {
    uint64_t ran = 0;
    int32_t has_eval = 0;
    double last_return = 0.0, last_abs = 0.0;
    status = aidrl_train(h, slice, &ran);
    check(status, h, "aidrl_train");
    trained += ran;
    aidrl_progress(h, &done, &total, NULL, &has_eval, &last_return, &last_abs);
    printf("trained %llu / %llu steps", (unsigned long long)done, (unsigned long long)total);
    if (has_eval)
      printf(" (last evaluation: mean return %.4f, mean |e| %.6f %s)", last_return, last_abs, unit);
    printf("\n");
    drain_log(h);
    if (status == AIDRL_DONE || status == AIDRL_STOPPED) break;
  }
  printf("trained_steps = %llu\n", (unsigned long long)done);
  if (save != NULL) {
    check(aidrl_save(h, save), h, "aidrl_save");
    printf("checkpoint = %s\n", save);
  }

  check(aidrl_evaluate(h, &mean_return, &std_return, &mean_abs, &std_abs), h, "aidrl_evaluate");
  printf("mean_return = %.10f\nstd_return = %.10f\nmean_abs_error = %.10f\nstd_abs_error = %.10f\n",
         mean_return, std_return, mean_abs, std_abs);
  printf("output_unit: %s (IAE in %s*s)\n", unit, unit);

  printf("tracking_mean_abs_error = %.10f\n", tracking_run(h, &iae));
  printf("tracking_iae = %.6f\n", iae);
  check(aidrl_close(h), 0, "aidrl_close");

  if (prior_manifest != NULL) {
    uint64_t p = 0;
    check(aidrl_open_file(prior_manifest, &p), 0, "aidrl_open_file (prior)");
    printf("prior_tracking_mean_abs_error = %.10f\n", tracking_run(p, &iae));
    printf("prior_tracking_iae = %.6f\n", iae);
    check(aidrl_close(p), 0, "aidrl_close");
  }
  return 0;
}
