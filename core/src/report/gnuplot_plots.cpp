// The report's plots: data files under plot_data/, one gnuplot script
// (plots.gp, re-runnable by hand from the report folder) and its PNG
// (pngcairo) and SVG renderings. Learning curves with an across-seed band
// and the prior's level (the paper's Fig. 3a), the tracking run's output
// against the set point (Fig. 3b), and its input with the saturation limits.
#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>
#include <aidrl/core/io.hpp>

#include "report_writers.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

extern char **environ;

namespace fs = std::filesystem;

namespace aidrl::report_detail {

namespace {

// Okabe-Ito: distinguishable with the common colour-vision deficiencies.
const char *const kMethodColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                      "#E69F00", "#56B4E9", "#F0E442"};
// Baselines in black and greys, each with its own dash pattern.
const char *const kBaselineColours[] = {"#000000", "#555555", "#888888"};

std::string method_colour(std::size_t i) {
  return kMethodColours[i % (sizeof kMethodColours / sizeof *kMethodColours)];
}
std::string baseline_colour(std::size_t i) {
  return kBaselineColours[i % (sizeof kBaselineColours / sizeof *kBaselineColours)];
}

// A gnuplot single-quoted string: nothing is special but the quote itself.
std::string quoted(const std::string &text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string number(double v) { return csv_number(v); }

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string curve_file(const MethodReport &m) {
  return "plot_data/" + data_file_stem("curve", m.runs.method) + ".csv";
}
std::string tracking_file(const std::string &kind, const std::string &id) {
  return "plot_data/" + data_file_stem("tracking_" + kind, id) + ".csv";
}

std::string curve_data(const MethodReport &m) {
  std::string s = "# steps,seeds,mean_return,std_return,mean_abs_error,std_abs_error (across seeds)\n";
  for (const CurvePoint &p : m.runs.curve)
    s += std::to_string(p.steps) + "," + std::to_string(p.seeds) + "," + number(p.mean_return.mean) + "," +
         number(p.mean_return.std) + "," + number(p.mean_abs_error.mean) + "," +
         number(p.mean_abs_error.std) + "\n";
  return s;
}

// The columns of a tracking data file: time, then the set point and the
// output of each output, then each input (1-based, as gnuplot counts).
struct TrackingColumns {
  std::size_t n_output, n_input;
  std::size_t setpoint(std::size_t i) const { return 2 + i; }
  std::size_t output(std::size_t i) const { return 2 + n_output + i; }
  std::size_t input(std::size_t j) const { return 2 + 2 * n_output + j; }
};

// The tracking run in the controller's view: row k is time k*Ts, the set
// points and inputs from then on, and the outputs measured then. The last
// row repeats the last set points and inputs so a step plot reaches the end.
std::string tracking_data(const ControllerRuns &c) {
  const MultiTrajectory &t = c.tracking;
  std::string s = "# time_s";
  for (const SignalLabel &o : c.outputs) s += ",setpoint_" + o.name;
  for (const SignalLabel &o : c.outputs) s += "," + o.name;
  for (const SignalLabel &u : c.inputs) s += "," + u.name + "_applied";
  s += ": set points and inputs held from time_s on, outputs measured at time_s\n";
  const std::size_t n = t.size();
  for (std::size_t k = 0; k <= n; ++k) {
    const std::size_t next = k < n ? k : n - 1;
    s += number(static_cast<double>(k) * t.sample_time_s);
    for (std::size_t i = 0; i < t.n_output(); ++i) s += "," + number(t.setpoint[i][next]);
    for (std::size_t i = 0; i < t.n_output(); ++i)
      s += "," + number(k == 0 ? t.initial_output[i] : t.output[i][k - 1]);
    for (std::size_t j = 0; j < t.n_input(); ++j) s += "," + number(t.input[j][next]);
    s += "\n";
  }
  return s;
}

// "(unit)" for an axis label, "" when the unit is unknown.
std::string axis_unit(const std::string &unit) {
  if (unit.empty()) return "";
  return unit == "mixed" ? " (mixed units)" : " (" + unit + ")";
}

// "h1" or "h1, h2" for an axis label.
std::string names_text(const std::vector<SignalLabel> &signals) {
  std::string s;
  for (const SignalLabel &x : signals) s += (s.empty() ? "" : ", ") + x.name;
  return s;
}

std::string seeds_text(const MethodReport &m) {
  const std::size_t n = m.runs.runs.size();
  return std::to_string(n) + (n == 1 ? " seed" : " seeds");
}

std::string title_prefix(const ReportData &d) {
  return d.experiment.empty() ? std::string() : d.experiment + ": ";
}

// One plot in both formats.
std::string both_formats(const std::string &name, int width, int height, const std::string &body) {
  return "do for [fmt in 'png svg'] {\n"
         "  if (fmt eq 'png') { set terminal pngcairo size " +
         std::to_string(width) + "," + std::to_string(height) +
         " noenhanced font fontspec } else { set terminal svg size " + std::to_string(width) + "," +
         std::to_string(height) +
         " noenhanced font fontspec background '#ffffff' }\n"
         "  set output " +
         quoted(name + ".") + ".fmt\n" + body + "  unset output\n}\n\n";
}

// The y range of the mean |e| plot, on a log axis: PPO starts an order of
// magnitude above the prior and ResidualPPO ends below it, and a linear axis
// squashes the part that matters into its bottom tenth.
std::pair<double, double> abs_error_range(const ReportData &d) {
  double lo = 0, hi = 0;
  auto include = [&](double low, double high) {
    if (!(low > 0)) return;
    lo = lo > 0 ? std::min(lo, low) : low;
    hi = std::max(hi, high);
  };
  for (const MethodReport &m : d.methods)
    for (const CurvePoint &p : m.runs.curve)
      include(p.mean_abs_error.mean, p.mean_abs_error.mean + p.mean_abs_error.std);
  for (const BaselineReport &b : d.baselines) include(b.folder.mean_abs_error, b.folder.mean_abs_error);
  if (!(lo > 0)) return {0.1, 10.0};
  return {lo / 1.5, hi * 2.0};  // room below the lowest mean and above for the key
}

std::string learning_curve(const ReportData &d, bool abs_error) {
  const int column = abs_error ? 5 : 3;
  const std::string what =
      abs_error ? (d.outputs.size() > 1 ? "mean |e| per step, summed over the outputs," : "mean |e| per step")
                : "mean return";
  std::string body = "  reset\n  set datafile separator ','\n  set grid\n  set key " +
                     std::string(abs_error ? "top right" : "bottom right") + " box opaque\n";
  body += "  set title " +
          quoted(title_prefix(d) + what + " on the fixed evaluation set, mean and std over seeds") + "\n";
  body += "  set xlabel 'training samples (environment steps)'\n";
  body += "  set format x '%.0s%c'\n  set xrange [0:*]\n";
  std::string lower;  // the band's lower edge
  const std::string mean = "$" + std::to_string(column), std = "$" + std::to_string(column + 1);
  if (abs_error) {
    const auto [lo, hi] = abs_error_range(d);
    const std::string unit = d.output_unit.empty() ? "" : d.output_unit + ", ";
    body += "  set ylabel " + quoted("mean |e| per step (" + unit + "log scale)") + "\n";
    body += "  set logscale y\n  set yrange [" + number(lo) + ":" + number(hi) + "]\n";
    body +=
        "  set ytics (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500)\n  set mytics 10\n";
    // A band reaching zero or below ends at the bottom of the log axis.
    lower = "(" + mean + "-" + std + " > " + number(lo) + " ? " + mean + "-" + std + " : " + number(lo) + ")";
  } else {
    body += "  set ylabel 'mean return (sum of rewards)'\n";
    body += "  set offsets graph 0, 0, 0.05, 0\n";
    lower = "(" + mean + "-" + std + ")";
  }
  body += "  set style fill transparent solid 0.2 noborder\n";
  std::vector<std::string> items;
  for (std::size_t i = 0; i < d.methods.size(); ++i) {
    const MethodReport &m = d.methods[i];
    const std::string c = quoted(method_colour(i)), file = quoted(curve_file(m));
    items.push_back(file + " using 1:" + lower + ":(" + mean + "+" + std + ") with filledcurves fc rgb " + c +
                    " notitle");
    items.push_back(file + " using 1:" + std::to_string(column) +
                    " with linespoints lw 2 pt 7 ps 0.7 lc rgb " + c + " title " +
                    quoted(m.runs.label + " (" + seeds_text(m) + ", band: ±1 std)"));
  }
  for (std::size_t i = 0; i < d.baselines.size(); ++i) {
    const BaselineFolder &b = d.baselines[i].folder;
    const double level = abs_error ? b.mean_abs_error : b.mean_return;
    items.push_back(number(level) + " with lines dt " + std::to_string(2 + i) + " lw 2 lc rgb " +
                    quoted(baseline_colour(i)) + " title " +
                    quoted(b.label + " (" + fixed(level, abs_error ? 3 : 1) +
                           (abs_error && !d.output_unit.empty() ? " " + d.output_unit : "") + ")"));
  }
  body += "  plot ";
  for (std::size_t i = 0; i < items.size(); ++i) body += (i ? ", \\\n       " : "") + items[i];
  return body + "\n";
}

// Every controller with a tracking run, baselines first: (kind, id, label, colour, runs).
struct Tracked {
  std::string file, label, colour;
  int dash;
  const ControllerRuns *runs;
};

std::vector<Tracked> tracked(const ReportData &d) {
  std::vector<Tracked> out;
  for (std::size_t i = 0; i < d.baselines.size(); ++i)
    if (d.baselines[i].closed_loop)
      out.push_back({tracking_file("baseline", d.baselines[i].folder.id), d.baselines[i].folder.label,
                     baseline_colour(i), 1, &*d.baselines[i].closed_loop});
  for (std::size_t i = 0; i < d.methods.size(); ++i)
    if (d.methods[i].closed_loop) {
      const ControllerRuns &c = *d.methods[i].closed_loop;
      const std::string seed = c.tracking_seed ? " (seed " + std::to_string(*c.tracking_seed) + ")" : "";
      out.push_back({tracking_file("method", d.methods[i].runs.method), d.methods[i].runs.label + seed,
                     method_colour(i), 1, &c});
    }
  return out;
}

std::string setpoints_text(const ReportData &d) {
  std::string s;
  for (const std::vector<double> &segment : d.tracking.setpoints) {
    std::string r;
    for (double v : segment) r += (r.empty() ? "" : ", ") + csv_number(v);
    s += (s.empty() ? "" : ", ") + (segment.size() > 1 ? "(" + r + ")" : r);
  }
  return s + (d.output_unit.empty() ? "" : " " + d.output_unit);
}

// A dash pattern per signal, so that several outputs of one controller (one
// colour) stay apart.
std::string dash(std::size_t signal) { return std::to_string(1 + 3 * signal); }

std::string tracking_output(const ReportData &d, const std::vector<Tracked> &t) {
  const std::size_t ny = d.outputs.size();
  const TrackingColumns col{ny, d.inputs.size()};
  std::string body = "  reset\n  set datafile separator ','\n  set grid\n  set key top right box opaque\n";
  body +=
      "  set title " +
      quoted(title_prefix(d) + "tracking set points " + setpoints_text(d) + ", " +
             std::to_string(d.tracking.steps_each) + " samples each, from " + d.tracking.start_description) +
      "\n";
  body += "  set xlabel 'time (s)'\n  set ylabel " +
          quoted((ny > 1 ? "outputs " : "output ") + names_text(d.outputs) + axis_unit(d.output_unit)) + "\n";
  body += "  set xrange [0:*]\n  set offsets graph 0, 0, 0.12, 0.05\n";
  std::vector<std::string> items;
  for (std::size_t i = 0; i < ny; ++i)
    items.push_back(quoted(t.front().file) + " using 1:" + std::to_string(col.setpoint(i)) +
                    " with steps dt 2 lw 2 lc rgb '#777777' title " +
                    quoted(ny > 1 ? "set point of " + d.outputs[i].name : "set point"));
  for (const Tracked &c : t)
    for (std::size_t i = 0; i < ny; ++i)
      items.push_back(quoted(c.file) + " using 1:" + std::to_string(col.output(i)) + " with lines lw 2 dt " +
                      dash(i) + " lc rgb " + quoted(c.colour) + " title " +
                      quoted(ny > 1 ? c.label + ": " + d.outputs[i].name : c.label));
  body += "  plot ";
  for (std::size_t i = 0; i < items.size(); ++i) body += (i ? ", \\\n       " : "") + items[i];
  return body + "\n";
}

// "0 and 10 <unit>" of each input.
std::string limits_text(const ReportData &d) {
  std::string s;
  for (std::size_t j = 0; j < d.input_bounds.size(); ++j) {
    const std::string unit = j < d.inputs.size() && !d.inputs[j].unit.empty() ? " " + d.inputs[j].unit : "";
    s += (j ? "; " : "") + csv_number(d.input_bounds[j].min) + " and " + csv_number(d.input_bounds[j].max) +
         unit;
    if (d.input_bounds.size() > 1 && j < d.inputs.size()) s += " for " + d.inputs[j].name;
  }
  return s;
}

std::string tracking_input(const ReportData &d, const std::vector<Tracked> &t) {
  const std::size_t nu = d.inputs.size();
  const TrackingColumns col{d.outputs.size(), nu};
  double lo = d.input_bounds.front().min, hi = d.input_bounds.front().max;
  for (const InputBounds &b : d.input_bounds) {
    lo = std::min(lo, b.min);
    hi = std::max(hi, b.max);
  }
  const double margin = 0.05 * (hi - lo);
  std::string body = "  reset\n  set datafile separator ','\n  set grid\n  set key top right box opaque\n";
  body += "  set title " + quoted(title_prefix(d) + "input of the tracking run, applied (after saturation)") +
          "\n";
  body += "  set xlabel 'time (s)'\n  set ylabel " +
          quoted((nu > 1 ? "inputs " : "input ") + names_text(d.inputs) + axis_unit(d.input_unit)) + "\n";
  body += "  set xrange [0:*]\n  set yrange [" + number(lo - margin) + ":" + number(hi + margin * 5) + "]\n";
  std::vector<std::string> items;
  for (std::size_t j = 0; j < d.input_bounds.size(); ++j)
    for (const double limit : {d.input_bounds[j].min, d.input_bounds[j].max})
      items.push_back(number(limit) + " with lines dt 3 lw 1.5 lc rgb '#999999' " +
                      (items.empty() ? "title " + quoted("saturation limits (" + limits_text(d) + ")")
                                     : std::string("notitle")));
  for (const Tracked &c : t)
    for (std::size_t j = 0; j < nu; ++j)
      items.push_back(quoted(c.file) + " using 1:" + std::to_string(col.input(j)) + " with steps lw 1.5 dt " +
                      dash(j) + " lc rgb " + quoted(c.colour) + " title " +
                      quoted(nu > 1 ? c.label + ": " + d.inputs[j].name : c.label));
  body += "  plot ";
  for (std::size_t i = 0; i < items.size(); ++i) body += (i ? ", \\\n       " : "") + items[i];
  return body + "\n";
}

// Runs gnuplot on the script in the report folder; its messages go to
// gnuplot.log there.
void render(const std::string &gnuplot, const std::string &out_dir, const std::string &script) {
  // Absolute: the child changes into out_dir before it opens the log.
  const std::string log = (fs::absolute(out_dir) / "gnuplot.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, out_dir.c_str());
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::string program = gnuplot, arg = script;
  char *argv[] = {program.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, gnuplot.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error("cannot run " + gnuplot + ": " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::string messages;
  try {
    messages = read_file(log);
  } catch (const Error &) {
  }
  if (messages.size() > 2000) messages = "..." + messages.substr(messages.size() - 2000);
  throw Error("gnuplot failed on " + (fs::path(out_dir) / script).string() +
              (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                                 : " (killed by a signal)") +
              ":\n" + messages);
}

}  // namespace

std::string data_file_stem(const std::string &kind, const std::string &id) {
  return kind + "_" + folder_safe(id);
}

std::vector<std::string> plot_names(const ReportData &d) {
  std::vector<std::string> names{"learning_curve_abs_error", "learning_curve_return"};
  if (!tracked(d).empty()) {
    names.push_back("tracking_output");
    names.push_back("tracking_input");
  }
  return names;
}

std::vector<std::string> write_plots(const ReportData &d, const std::string &out_dir,
                                     const std::string &gnuplot) {
  std::vector<std::string> files;
  make_dirs((fs::path(out_dir) / "plot_data").string());
  auto data_file = [&](const std::string &name, const std::string &text) {
    write_file_atomic((fs::path(out_dir) / name).string(), text);
    files.push_back(name);
  };
  for (const MethodReport &m : d.methods) data_file(curve_file(m), curve_data(m));
  const std::vector<Tracked> runs = tracked(d);
  for (const Tracked &t : runs) data_file(t.file, tracking_data(*t.runs));

  std::string script =
      "# The plots of an aidrl report. Re-render from this folder with: gnuplot plots.gp\n"
      "set encoding utf8\nfontspec = 'Liberation Sans,12'\n\n";
  script += both_formats("learning_curve_abs_error", 1000, 600, learning_curve(d, true));
  script += both_formats("learning_curve_return", 1000, 600, learning_curve(d, false));
  if (!runs.empty()) {
    script += both_formats("tracking_output", 1000, 550, tracking_output(d, runs));
    script += both_formats("tracking_input", 1000, 550, tracking_input(d, runs));
  }
  data_file("plots.gp", script);
  if (gnuplot.empty()) return files;
  render(gnuplot, out_dir, "plots.gp");
  files.push_back("gnuplot.log");
  // gnuplot exits 0 after some errors inside a loop; a missing plot is one.
  for (const std::string &name : plot_names(d))
    for (const char *ext : {".png", ".svg"}) {
      std::error_code ec;
      const fs::path plot = fs::path(out_dir) / (name + ext);
      if (!fs::is_regular_file(plot, ec) || fs::file_size(plot, ec) == 0)
        throw Error("gnuplot did not write " + plot.string() + "; its messages are in " +
                    (fs::path(out_dir) / "gnuplot.log").string());
      files.push_back(name + ext);
    }
  return files;
}

}  // namespace aidrl::report_detail
