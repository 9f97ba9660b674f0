// `aidrl evaluate`, `aidrl simulate` and `aidrl train`: the commands that
// open a manifest and run its closed loop.
#include "cli.hpp"
#include "output.hpp"
#include "progress.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/trainer.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::cli {

namespace {

std::string evaluation_csv(const std::vector<EvalEpisode> &episodes, const EvalResult &r) {
  std::string csv = "episode,return,mean_abs_error_cm\n";
  for (std::size_t i = 0; i < episodes.size(); ++i)
    csv += std::to_string(episodes[i].index) + "," + csv_number(r.returns[i]) + "," +
           csv_number(r.mean_abs_errors[i]) + "\n";
  return csv;
}

std::vector<double> parse_list(const std::string &text, const char *option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    char *stop = nullptr;
    const double v = std::strtod(item.c_str(), &stop);
    if (item.empty() || *stop != '\0' || !std::isfinite(v))
      throw ManifestError(std::string(option) + " '" + text + "': '" + item +
                          "' is not a number; give comma-separated numbers, e.g. 2,6,9,4,1");
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

// Default output files are never replaced silently. A file at a default
// path (one the user did not name) is refused before anything runs, so a
// rig is not driven for an hour only to fail at the end; --force replaces
// it. A path given on the command line is the user's choice: it is
// replaced, and the summary says so.
struct OutputFile {
  std::string path;
  bool given = false;    ///< named on the command line
  bool existed = false;  ///< a file was there when the command started
};

void claim_output(OutputFile &f, bool force, const char *option) {
  if (f.path.empty()) return;
  std::error_code ec;
  f.existed = fs::symlink_status(f.path, ec).type() != fs::file_type::not_found;
  if (f.existed && !f.given && !force)
    throw Error("'" + f.path + "' already exists in " + fs::absolute(f.path).parent_path().string() +
                " and would be replaced by the default " + option + "; pass --force to replace it, or " +
                option + " PATH to write elsewhere");
}

std::string replaced_note(const OutputFile &f) {
  return f.existed ? " (replaced the file that was there)" : "";
}

// A finished evaluation of the prior alone, to put the learner in context;
// like any evaluation on a real-time plant it ends at a stop request.
EvalResult evaluate_prior_alone(Session &s) {
  ClosedLoop prior_loop(s.plant(), s.prior(), nullptr, s.task());
  return evaluate(prior_loop, s.eval_episodes(), s.task().episode_steps,
                  static_cast<uint64_t>(s.evaluation().integer("seed")),
                  s.plant().info().realtime ? s.stop_flag() : nullptr);
}

// ---------------------------------------------------------------- evaluate

struct EvaluateOptions : ManifestOptions {
  std::string checkpoint;
  std::string csv = "evaluation.csv";
  bool csv_given = false;
  bool force = false;
};

void run_evaluate(const EvaluateOptions &o) {
  OutputFile csv{o.csv, o.csv_given};
  claim_output(csv, o.force, "--csv");
  install_stop_handlers();  // before the plant is opened
  auto session = open_session(load_manifest(o), o);
  if (!o.checkpoint.empty()) load_learner_from_checkpoint(*session, o.checkpoint);
  const EvalResult r = session->evaluate();
  // A simulator's evaluation runs to its end; a stop during it still means
  // the caller asked for no result.
  throw_if_stop_requested(&stop_flag(), "during the evaluation; no figures written");
  if (!o.csv.empty()) write_file_atomic(o.csv, evaluation_csv(session->eval_episodes(), r));
  if (o.json) {
    nlohmann::json j = eval_json(r);
    j["manifest"] = o.manifest;
    j["csv"] = o.csv;
    if (!o.checkpoint.empty()) j["checkpoint"] = o.checkpoint;
    print_json(j);
  } else {
    std::printf("%s: %s\n", o.manifest.c_str(), eval_text(r).c_str());
    if (!o.csv.empty())
      std::printf("per-episode figures written to %s%s\n", o.csv.c_str(), replaced_note(csv).c_str());
  }
}

// ---------------------------------------------------------------- simulate

struct SimulateOptions : ManifestOptions {
  std::string setpoints = "2,6,9,4,1";
  int steps_each = 200;
  std::string initial;
  std::string checkpoint;
  std::string out = "simulation.csv";
  bool out_given = false;
  bool force = false;
  uint64_t seed = 0;
};

// --initial as a state vector (all zero without it), checked against the plant.
std::vector<double> initial_state(const SimulateOptions &o, const PlantInfo &info) {
  std::vector<double> x0(info.n_state, 0.0);
  if (o.initial.empty()) return x0;
  x0 = parse_list(o.initial, "--initial");
  if (x0.size() != info.n_state)
    throw ManifestError("--initial: " + std::to_string(x0.size()) + " values, the plant has " +
                        std::to_string(info.n_state) + " states (" + std::to_string(info.n_state) +
                        " needed)");
  require_admissible_initial_state(info, x0, "--initial");
  return x0;
}

// The trajectory CSV's header: set points, states, inputs (applied and the
// prior's), the integral errors when the task has them, the reward.
std::string trajectory_header(const PlantInfo &info, bool with_z) {
  std::string csv = "time_s,step,";
  for (uint32_t j = 0; j < info.n_output; ++j) csv += "setpoint_" + info.output_names[j] + ",";
  for (uint32_t i = 0; i < info.n_state; ++i) csv += info.state_names[i] + "_" + info.state_units[i] + ",";
  for (uint32_t k = 0; k < info.n_input; ++k)
    csv += info.input_names[k] + "_applied," + info.input_names[k] + "_prior,";
  if (with_z)
    for (uint32_t j = 0; j < info.n_output; ++j)
      csv += "z_" + info.output_names[j] + ",z_observed_" + info.output_names[j] + ",";
  return csv + "reward\n";
}

// One row of the trajectory CSV; step 0 (the start) has no input or reward.
std::string trajectory_row(ClosedLoop &loop, const PlantInfo &info, bool with_z, int step, double reward) {
  std::string csv = csv_number(step * info.sample_time_s) + "," + std::to_string(step) + ",";
  for (double r : loop.r()) csv += csv_number(r) + ",";
  for (double x : loop.x()) csv += csv_number(x) + ",";
  for (uint32_t k = 0; k < info.n_input; ++k)
    csv += (step == 0 ? std::string() : csv_number(loop.u_applied()[k])) + "," +
           (step == 0 ? std::string() : csv_number(loop.u_prior()[k])) + ",";
  if (with_z)
    for (uint32_t j = 0; j < info.n_output; ++j)
      csv += csv_number(loop.z()[j]) + "," +
             csv_number(loop.observation()[info.n_state + info.n_output + j]) + ",";
  return csv + (step == 0 ? std::string() : csv_number(reward)) + "\n";
}

// What a tracking run adds up.
struct TrackingTotals {
  int steps = 0;
  double reward = 0.0, abs_error = 0.0;
};

// The tracking run: each set point held for steps_each samples, every
// sample a row of csv.
TrackingTotals track(Session &session, const SimulateOptions &o, const std::vector<double> &setpoints,
                     const std::vector<double> &x0, std::string &csv) {
  ClosedLoop &loop = session.loop();
  const PlantInfo &info = session.plant().info();
  const bool with_z = session.task().integral_error;
  TrackingTotals totals;
  const int total_steps = static_cast<int>(setpoints.size()) * o.steps_each;
  for (std::size_t s = 0; s < setpoints.size(); ++s) {
    std::vector<double> r(info.n_output, setpoints[s]);
    if (s == 0) {
      loop.start(o.seed, info.simulator ? x0.data() : nullptr, r.data());
      csv += trajectory_row(loop, info, with_z, 0, 0.0);
    } else {
      loop.set_setpoint(r.data());
    }
    for (int t = 0; t < o.steps_each; ++t) {
      throw_if_stop_requested(&stop_flag(), "during the tracking run at sample " +
                                                std::to_string(totals.steps) + " of " +
                                                std::to_string(total_steps) + "; no trajectory written");
      const double reward = loop.step(false, false, false);
      ++totals.steps;
      totals.reward += reward;
      for (uint32_t j = 0; j < info.n_output; ++j) totals.abs_error += std::fabs(loop.r()[j] - loop.y()[j]);
      csv += trajectory_row(loop, info, with_z, totals.steps, reward);
    }
  }
  return totals;
}

void run_simulate(const SimulateOptions &o) {
  OutputFile out{o.out, o.out_given};
  claim_output(out, o.force, "--out");
  install_stop_handlers();  // before the plant is opened
  auto session = open_session(load_manifest(o), o);
  if (!o.checkpoint.empty()) load_learner_from_checkpoint(*session, o.checkpoint);
  const PlantInfo &info = session->plant().info();
  const std::vector<double> setpoints = parse_list(o.setpoints, "--setpoints");
  require_admissible_setpoints(info, setpoints, "--setpoints");  // before the plant is driven
  const std::vector<double> x0 = initial_state(o, info);
  std::string csv = trajectory_header(info, session->task().integral_error);
  const TrackingTotals totals = track(*session, o, setpoints, x0, csv);
  write_file_atomic(o.out, csv);
  const int step = totals.steps;
  const double abs_error = totals.abs_error;
  const double mean_abs = step ? abs_error / step : 0.0;
  if (o.json) {
    print_json({{"manifest", o.manifest},
                {"csv", o.out},
                {"steps", step},
                {"total_return", totals.reward},
                {"mean_abs_error_cm", mean_abs},
                {"iae_cm_s", abs_error * info.sample_time_s}});
  } else {
    std::printf("%s: tracking run of %d steps over set points %s: mean |e| %.6f cm per step, IAE %.3f cm*s\n",
                o.manifest.c_str(), step, o.setpoints.c_str(), mean_abs, abs_error * info.sample_time_s);
    std::printf("trajectory written to %s%s\n", o.out.c_str(), replaced_note(out).c_str());
  }
}

// ---------------------------------------------------------------- train

struct TrainOptions : ManifestOptions {
  long long seed = -1;
  long long steps = -1;
  std::string out;
  bool resume = false;
  bool force = false;  // --force: resume a checkpoint of other settings
  bool no_progress = false;
};

void run_train(TrainOptions o) {
  install_stop_handlers();  // before the plant is opened
  Manifest manifest = load_manifest(o);
  if (o.seed >= 0) manifest.set_override("training", "seed", std::to_string(o.seed));
  if (o.steps >= 0) manifest.set_override("training", "total_steps", std::to_string(o.steps));
  auto session = open_session(std::move(manifest), o);
  if (o.out.empty())
    o.out = (fs::path("runs") /
             (fs::path(o.manifest).stem().string() + "-seed" + std::to_string(session->seed())))
                .string();
  const std::string previous = find_latest_checkpoint(o.out);
  if (!previous.empty() && !o.resume)
    throw Error("run folder '" + o.out + "' already holds checkpoints (" + previous +
                "); add --resume to continue that run, or choose another --out");
  Trainer trainer(*session, o.out);
  if (o.resume && !previous.empty())
    trainer.resume(previous, o.force ? ResumeMode::Force : ResumeMode::Strict);
  ProgressDisplay progress(o.no_progress);
  TrainOutcome outcome = trainer.run(&progress);
  progress.finish();

  std::optional<EvalResult> prior_eval;
  // Not after a stop: the user asked for the run to end, not for more runs.
  if (session->prior() != nullptr && !outcome.stopped) prior_eval = evaluate_prior_alone(*session);
  const TrainProgress &p = outcome.progress;
  const double rate = p.train_seconds > 0 ? static_cast<double>(p.steps) / p.train_seconds : 0.0;
  if (o.json) {
    nlohmann::json j = eval_json(p.last_eval);
    j["manifest"] = o.manifest;
    j["out"] = o.out;
    j["seed"] = session->seed();
    j["steps"] = p.steps;
    j["updates"] = p.updates;
    j["steps_per_second"] = rate;
    j["completed"] = outcome.completed;
    j["checkpoint"] = outcome.final_checkpoint;
    if (prior_eval) j["prior"] = eval_json(*prior_eval);
    print_json(j);
  } else {
    std::printf("%s: trained %llu steps (%llu updates, %.0f steps/s) with seed %llu\n", o.manifest.c_str(),
                static_cast<unsigned long long>(p.steps), static_cast<unsigned long long>(p.updates), rate,
                static_cast<unsigned long long>(session->seed()));
    std::printf("  learner:     %s\n", eval_text(p.last_eval).c_str());
    if (prior_eval) std::printf("  prior alone: %s\n", eval_text(*prior_eval).c_str());
    std::printf("run folder: %s (manifest.toml, training.csv, evaluations.csv, checkpoints/, %s)\n",
                o.out.c_str(), fs::path(outcome.final_checkpoint).filename().c_str());
  }
  if (outcome.stopped)
    std::fprintf(stderr, "aidrl: stopped at step %llu; continue with: aidrl train %s --out %s --resume\n",
                 static_cast<unsigned long long>(p.steps), o.manifest.c_str(), o.out.c_str());
}

void add_evaluate_command(CLI::App &app) {
  auto eo = std::make_shared<EvaluateOptions>();
  CLI::App *evaluate_cmd =
      app.add_subcommand("evaluate", "Run the fixed evaluation set with the deterministic policy");
  add_manifest_options(*evaluate_cmd, *eo);
  evaluate_cmd->add_option("--checkpoint", eo->checkpoint, "Load the learner from this checkpoint")
      ->check(CLI::ExistingFile);
  CLI::Option *csv_opt =
      evaluate_cmd
          ->add_option(
              "--csv", eo->csv,
              "Per-episode CSV to write (\"\" for none); an existing file at the default path is not replaced without "
              "--force, a path given here is")
          ->capture_default_str();
  evaluate_cmd->add_flag("--force", eo->force, "Replace an existing file at the default --csv path");
  evaluate_cmd->callback([eo, csv_opt] {
    eo->csv_given = csv_opt->count() > 0;
    run_evaluate(*eo);
  });
}

void add_simulate_command(CLI::App &app) {
  auto so = std::make_shared<SimulateOptions>();
  CLI::App *simulate_cmd =
      app.add_subcommand("simulate", "A tracking run over a list of set points, written as CSV");
  add_manifest_options(*simulate_cmd, *so);
  simulate_cmd
      ->add_option("--setpoints", so->setpoints,
                   "Set points, comma-separated, each held --steps-each samples")
      ->capture_default_str();
  simulate_cmd->add_option("--steps-each", so->steps_each, "Samples per set point")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  simulate_cmd->add_option("--initial", so->initial,
                           "Initial state, comma-separated (default: all zero, empty tanks)");
  simulate_cmd->add_option("--checkpoint", so->checkpoint, "Load the learner from this checkpoint")
      ->check(CLI::ExistingFile);
  CLI::Option *out_opt =
      simulate_cmd
          ->add_option(
              "--out", so->out,
              "CSV file to write; an existing file at the default path is not replaced without --force, a path given "
              "here is")
          ->capture_default_str();
  simulate_cmd->add_flag("--force", so->force, "Replace an existing file at the default --out path");
  simulate_cmd->add_option("--seed", so->seed, "Seed of plant noise")->capture_default_str();
  simulate_cmd->callback([so, out_opt] {
    so->out_given = out_opt->count() > 0;
    run_simulate(*so);
  });
}

void add_train_command(CLI::App &app) {
  auto to = std::make_shared<TrainOptions>();
  CLI::App *train_cmd =
      app.add_subcommand("train", "Train the learner (Algorithm 1) and evaluate it on a schedule");
  add_manifest_options(*train_cmd, *to);
  train_cmd->add_option("--seed", to->seed, "Training seed (overrides [training] seed)")
      ->check(CLI::NonNegativeNumber);
  train_cmd->add_option("--steps", to->steps, "Environment steps (overrides [training] total_steps)")
      ->check(CLI::NonNegativeNumber);
  train_cmd->add_option("--out", to->out, "Run folder (default: runs/<manifest>-seed<N>)");
  train_cmd->add_flag("--resume", to->resume, "Continue the run in --out from its latest checkpoint");
  train_cmd->add_flag(
      "--force", to->force,
      "With --resume: continue even if the checkpoint was written under other settings (warns)");
  train_cmd->add_flag("--no-progress", to->no_progress, "No progress display");
  train_cmd->callback([to] { run_train(*to); });
}

}  // namespace

void add_run_commands(CLI::App &app) {
  add_evaluate_command(app);
  add_simulate_command(app);
  add_train_command(app);
}

}  // namespace aidrl::cli
