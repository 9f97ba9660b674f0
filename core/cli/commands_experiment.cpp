// `aidrl experiment`: every (method, seed) of an experiment file, in
// parallel, resumable, shardable across machines.
#include "arguments.hpp"
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/experiment.hpp>

#include <chrono>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace aidrl::cli {

namespace {

struct ExperimentCliOptions {
  std::string file;
  std::string out;
  unsigned jobs = 0;
  std::string shard;
  bool json = false;
  int verbose = 0;
};

void parse_shard(const std::string &text, unsigned &index, unsigned &count) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    index = static_cast<unsigned>(std::stoul(text.substr(0, slash)));
    count = static_cast<unsigned>(std::stoul(text.substr(slash + 1)));
  } catch (const std::exception &) {
    throw ManifestError("--shard '" + text +
                        "': expected I/N with 0 <= I < N, e.g. --shard 0/4 (a Slurm array "
                        "task passes --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
  }
  if (count == 0 || index >= count)
    throw ManifestError("--shard '" + text + "': I must be in 0.." + std::to_string(count ? count - 1 : 0));
}

void run(ExperimentCliOptions o) {
  install_stop_handlers();  // before any plant is opened
  apply_verbosity(o.verbose);
  const ExperimentSpec spec = ExperimentSpec::load(o.file);
  if (o.out.empty()) o.out = (fs::path("runs") / folder_safe(spec.name)).string();
  ExperimentOptions eo;
  eo.out_dir = o.out;
  eo.jobs = o.jobs;
  if (!o.shard.empty()) parse_shard(o.shard, eo.shard_index, eo.shard_count);
  eo.stop = &stop_flag();
  const bool tty = isatty(2) != 0;
  auto last_line = std::chrono::steady_clock::now() - std::chrono::hours(1);
  eo.on_progress = [&](const ExperimentProgress &p) {
    if (o.json) return;
    // In a log (not a terminal) one line every 10 s and the last one are enough.
    const auto now = std::chrono::steady_clock::now();
    const bool last = p.finished + p.skipped + p.failed == p.units;
    if (!tty && !last && now - last_line < std::chrono::seconds(10)) return;
    last_line = now;
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.steps) / p.elapsed_s : 0;
    const double frac =
        p.total_steps ? static_cast<double>(p.steps) / static_cast<double>(p.total_steps) : 1.0;
    const double left = frac > 0 ? p.elapsed_s * (1 - frac) / frac : 0;
    char line[256];
    std::snprintf(
        line, sizeof line,
        "runs %zu/%zu done (%zu skipped, %zu failed, %zu running)  %llu/%llu steps  %.0f steps/s  %.0fs left",
        p.finished + p.skipped, p.units, p.skipped, p.failed, p.running,
        static_cast<unsigned long long>(p.steps), static_cast<unsigned long long>(p.total_steps), rate, left);
    if (tty)
      std::fprintf(stderr, "\r%s   ", line);
    else
      std::fprintf(stderr, "aidrl: experiment: %s\n", line);
  };
  const ExperimentOutcome r = run_experiment(spec, eo);
  if (tty && !o.json) std::fputc('\n', stderr);
  for (const std::string &f : r.failures) std::fprintf(stderr, "aidrl: error: run failed: %s\n", f.c_str());
  const ExperimentProgress &p = r.progress;
  if (o.json) {
    print_json({{"experiment", spec.name},
                {"out", o.out},
                {"units", p.units},
                {"finished", p.finished},
                {"skipped", p.skipped},
                {"failed", p.failed},
                {"steps", p.steps},
                {"seconds", p.elapsed_s},
                {"steps_per_second", p.elapsed_s > 0 ? static_cast<double>(p.steps) / p.elapsed_s : 0.0},
                {"failures", r.failures},
                {"stopped", r.stopped}});
  } else {
    std::printf(
        "%s: %zu runs (%zu trained, %zu already finished, %zu failed) of %zu methods x %zu seeds in %.1f s\n",
        spec.name.c_str(), p.units, p.finished, p.skipped, p.failed, spec.methods.size(), spec.seeds.size(),
        p.elapsed_s);
    std::printf("run folders: %s  (report: aidrl report %s)\n", o.out.c_str(), o.out.c_str());
  }
  if (!r.failures.empty())
    throw Error(std::to_string(r.failures.size()) + " run(s) failed; see the messages above");
}

}  // namespace

void add_experiment_command(CLI::App &app) {
  auto o = std::make_shared<ExperimentCliOptions>();
  CLI::App *cmd = app.add_subcommand(
      "experiment",
      "Train every (method, seed) of an experiment file in parallel; re-running skips finished runs "
      "and resumes interrupted ones");
  cmd->add_option("file", o->file, "Experiment file (TOML)")->required()->check(input_file("experiment"));
  cmd->add_option("--out", o->out, "Output folder (default: runs/<experiment name>)");
  cmd->add_option("-j,--jobs", o->jobs, "Parallel runs (default: the machine's cores)")
      ->check(whole_number(1, UINT_MAX, "POSITIVE"));
  cmd->add_option("--shard", o->shard, "Run only share I of N of the units (0 <= I < N), for job arrays");
  cmd->add_flag("--json", o->json, "Print one JSON object instead of text");
  add_verbose_flag(*cmd, o->verbose);
  cmd->callback([o] { run(*o); });
}

}  // namespace aidrl::cli
