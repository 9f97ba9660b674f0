// `aidrl evaluate`, `aidrl simulate` and `aidrl train`: the commands that
// open a manifest and run its closed loop.
#include "arguments.hpp"
#include "cli.hpp"
#include "output.hpp"
#include "progress.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/logging.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/tracking.hpp>
#include <aidrl/core/trainer.hpp>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::cli {

namespace {

// The per-episode CSV: the summed figures, then with several outputs each
// output's mean |e| (no units in the names; the plant's units are in the
// JSON output and the docs).
std::string evaluation_csv(const std::vector<EvalEpisode> &episodes, const EvalResult &r,
                           const PlantInfo &plant) {
  const bool per_output = plant.n_output > 1 && r.output_abs_errors.size() == plant.n_output;
  std::string csv = "episode,return,mean_abs_error";
  if (per_output)
    for (const std::string &name : plant.output_names) csv += ",mean_abs_error_" + name;
  csv += "\n";
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    csv += std::to_string(episodes[i].index) + "," + csv_number(r.returns[i]) + "," +
           csv_number(r.mean_abs_errors[i]);
    if (per_output)
      for (const std::vector<double> &errors : r.output_abs_errors) csv += "," + csv_number(errors[i]);
    csv += "\n";
  }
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
                          "' is not a number; give comma-separated numbers, e.g. 1,2.5,4");
    out.push_back(v);
    start = end + 1;
  }
  return out;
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
  if (!o.csv.empty())
    write_file_atomic(o.csv, evaluation_csv(session->eval_episodes(), r, session->plant().info()));
  if (o.json) {
    nlohmann::json j = eval_json(r, session->plant().info());
    j["manifest"] = o.manifest;
    j["csv"] = o.csv;
    if (!o.checkpoint.empty()) j["checkpoint"] = o.checkpoint;
    print_json(j);
  } else {
    std::printf("%s: %s\n", o.manifest.c_str(), eval_text(r, session->plant().info()).c_str());
    if (!o.csv.empty())
      std::printf("per-episode figures written to %s%s\n", o.csv.c_str(), replaced_note(csv).c_str());
  }
}

// ---------------------------------------------------------------- simulate

struct SimulateOptions : ManifestOptions {
  std::string setpoints;  ///< "" : the manifest's [tracking] setpoints
  int steps_each = 0;     ///< 0 : the manifest's [tracking] steps_each
  std::string initial;    ///< "" : the manifest's [tracking] start_state
  std::string checkpoint;
  std::string out = "simulation.csv";
  bool out_given = false;
  bool force = false;
  uint64_t seed = 0;
};

std::string list_of_names(const std::vector<std::string> &names) {
  std::string out;
  for (const std::string &n : names) out += (out.empty() ? "" : ", ") + printable(n);
  return out;
}

// The lists of --setpoints, one per output: "5,10;8,12" is two lists.
std::vector<std::vector<double>> setpoint_lists(const std::string &text) {
  std::vector<std::vector<double>> lists;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(';', start);
    lists.push_back(parse_list(text.substr(start, end - start), "--setpoints"));
    if (end == std::string::npos) return lists;
    start = end + 1;
  }
}

// --setpoints as segments ([segment][output]): one comma-separated list per
// output, the lists separated by ';', all of one length, each value one its
// output admits. One list for a plant with several outputs is refused
// rather than given to every output: their ranges and units may differ.
std::vector<std::vector<double>> setpoints_option(const std::string &text, const PlantInfo &info) {
  const std::vector<std::vector<double>> lists = setpoint_lists(text);
  const std::string at = "--setpoints: ";
  if (lists.size() != info.n_output)
    throw ManifestError(
        at + std::to_string(lists.size()) + (lists.size() == 1 ? " list" : " lists") +
        " of set points, but the plant has " + std::to_string(info.n_output) + " outputs (" +
        list_of_names(info.output_names) +
        "); give one comma-separated list per output, separated by ';', e.g. --setpoints '1,2;3,4'");
  std::vector<std::vector<double>> segments(lists.front().size(), std::vector<double>(info.n_output));
  for (uint32_t j = 0; j < info.n_output; ++j) {
    if (lists[j].size() != segments.size())
      throw ManifestError(at + "output " + printable(info.output_names[j]) + " has " +
                          std::to_string(lists[j].size()) + " set points, the first output " +
                          std::to_string(segments.size()) + "; give every output the same number");
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const std::string problem = setpoint_problem(info, j, lists[j][s]);
      if (!problem.empty()) throw ManifestError(at + problem);
      segments[s][j] = lists[j][s];
    }
  }
  return segments;
}

// --initial as a state vector, checked against the plant.
std::vector<double> initial_state(const SimulateOptions &o, const PlantInfo &info) {
  if (!info.simulator)
    throw ManifestError("--initial: the plant is " +
                        std::string(info.realtime ? "a real-time device" : "not a simulator") +
                        ": it starts from the state it is in; leave --initial out");
  const std::vector<double> x0 = parse_list(o.initial, "--initial");
  if (x0.size() != info.n_state)
    throw ManifestError("--initial: " + std::to_string(x0.size()) + " values, the plant has " +
                        std::to_string(info.n_state) + " states (" + list_of_names(info.state_names) + ")");
  require_admissible_initial_state(info, x0, "--initial");
  return x0;
}

// The run: the session's [tracking] plan with the options that replace
// parts of it, all checked before the plant is driven.
TrackingPlan simulate_plan(Session &session, const SimulateOptions &o) {
  const PlantInfo &info = session.plant().info();
  TrackingPlan plan = session.tracking();
  if (!o.setpoints.empty()) plan.setpoints = setpoints_option(o.setpoints, info);
  if (o.steps_each > 0) plan.steps_each = o.steps_each;
  if (!o.initial.empty()) {
    plan.start_state = initial_state(o, info);
    plan.start_description = describe_start_state(info, plan.start_state, "the state given by --initial");
  }
  if (static_cast<long long>(plan.setpoints.size()) * plan.steps_each > INT_MAX)
    throw ManifestError("--steps-each " + std::to_string(plan.steps_each) + ": " +
                        std::to_string(plan.setpoints.size()) +
                        " set points of that many samples are more than a run can hold; give fewer samples");
  return plan;
}

// The output's column: its name, or "<name>_measured" when a state has the
// same name (a plant that measures one of its states).
std::string output_column(const PlantInfo &info, uint32_t j) {
  const std::string &name = info.output_names[j];
  for (const std::string &state : info.state_names)
    if (state == name) return name + "_measured";
  return name;
}

// The trajectory CSV's header, named from the plant (no units in names):
// set points, states, outputs, inputs (applied and the prior's), the
// integral errors when the task has them, the reward.
std::string trajectory_header(const PlantInfo &info, bool with_z) {
  std::string csv = "time_s,step,";
  for (uint32_t j = 0; j < info.n_output; ++j) csv += "setpoint_" + info.output_names[j] + ",";
  for (uint32_t i = 0; i < info.n_state; ++i) csv += info.state_names[i] + ",";
  for (uint32_t j = 0; j < info.n_output; ++j) csv += output_column(info, j) + ",";
  for (uint32_t k = 0; k < info.n_input; ++k)
    csv += info.input_names[k] + "_applied," + info.input_names[k] + "_prior,";
  if (with_z)
    for (uint32_t j = 0; j < info.n_output; ++j)
      csv += "z_" + info.output_names[j] + ",z_observed_" + info.output_names[j] + ",";
  return csv + "reward\n";
}

// One row of the trajectory CSV; step 0 (the start) has no input or reward.
std::string trajectory_row(const ClosedLoop &loop, const PlantInfo &info, bool with_z, int step,
                           double reward) {
  std::string csv = csv_number(step * info.sample_time_s) + "," + std::to_string(step) + ",";
  for (double r : loop.r()) csv += csv_number(r) + ",";
  for (double x : loop.x()) csv += csv_number(x) + ",";
  for (double y : loop.y()) csv += csv_number(y) + ",";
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
  double reward = 0.0, abs_error = 0.0;  ///< abs_error: sum over steps and outputs
  std::vector<double> output_abs_error;  ///< [output]: sum over steps
};

// The tracking run, every sample a row of csv. A stop request ends it
// before the next sample (the plant may be a rig).
TrackingTotals track(Session &session, const TrackingPlan &plan, uint64_t seed, std::string &csv) {
  const PlantInfo &info = session.plant().info();
  const bool with_z = session.task().integral_error;
  TrackingTotals totals;
  totals.output_abs_error.assign(info.n_output, 0.0);
  auto on_sample = [&](const ClosedLoop &loop, const TrackingSample &sample) {
    csv += trajectory_row(loop, info, with_z, sample.step, sample.reward);
    if (sample.step == 0) return;
    ++totals.steps;
    totals.reward += sample.reward;
    for (uint32_t j = 0; j < info.n_output; ++j) {
      const double e = std::fabs(loop.r()[j] - loop.y()[j]);
      totals.abs_error += e;
      totals.output_abs_error[j] += e;
    }
  };
  try {
    run_tracking(session.loop(), info, plan, seed, &stop_flag(), on_sample);
  } catch (const StopRequested &e) {
    throw StopRequested(std::string(e.what()) + "; no trajectory written");
  }
  return totals;
}

// The set points for people: "2, 6, 9, 4, 1 cm", or per output
// "h1: 5, 10 cm; h2: 8, 12 cm".
std::string setpoints_text(const TrackingPlan &plan, const PlantInfo &info) {
  std::string text;
  for (uint32_t j = 0; j < info.n_output; ++j) {
    std::string values;
    for (const std::vector<double> &segment : plan.setpoints)
      values += (values.empty() ? "" : ", ") + csv_number(segment[j]);
    values += unit_suffix(info.output_units[j]);
    text += info.n_output == 1 ? values : (j ? "; " : "") + printable(info.output_names[j]) + ": " + values;
  }
  return text;
}

nlohmann::json simulate_json(const SimulateOptions &o, const TrackingPlan &plan, const TrackingTotals &t,
                             const PlantInfo &info) {
  const double ts = info.sample_time_s;
  const double steps = t.steps > 0 ? t.steps : 1;
  nlohmann::json j = {{"manifest", o.manifest},
                      {"csv", o.out},
                      {"steps", t.steps},
                      {"steps_each", plan.steps_each},
                      {"setpoints", plan.setpoints},
                      {"start", plan.start_description},
                      {"total_return", t.reward},
                      {"mean_abs_error", t.abs_error / steps},
                      {"iae", t.abs_error * ts}};
  j.update(unit_json(info));
  if (info.n_output > 1) {
    nlohmann::json outputs = nlohmann::json::array();
    for (uint32_t k = 0; k < info.n_output; ++k)
      outputs.push_back({{"name", info.output_names[k]},
                         {"unit", info.output_units[k]},
                         {"mean_abs_error", t.output_abs_error[k] / steps},
                         {"iae", t.output_abs_error[k] * ts}});
    j["outputs"] = outputs;
  }
  return j;
}

// The figures for people, in the plant's units; the sums over outputs of
// different units carry none, and the line says so.
void print_simulate_text(const SimulateOptions &o, const TrackingPlan &plan, const TrackingTotals &t,
                         const PlantInfo &info, const OutputFile &out) {
  const bool mixed = common_unit(info.output_units) == "mixed";
  const std::string unit = mixed ? std::string() : unit_suffix(common_unit(info.output_units));
  const std::string iae_unit = mixed ? std::string(" (sums over outputs in mixed units)") : unit + "*s";
  const double mean_abs = t.steps ? t.abs_error / t.steps : 0.0;
  std::printf(
      "%s: tracking run of %d steps over set points %s, %d samples each, from %s: mean |e| %.6f%s per "
      "step, IAE %.3f%s\n",
      o.manifest.c_str(), t.steps, setpoints_text(plan, info).c_str(), plan.steps_each,
      plan.start_description.c_str(), mean_abs, unit.c_str(), t.abs_error * info.sample_time_s,
      iae_unit.c_str());
  if (info.n_output > 1)
    for (uint32_t k = 0; k < info.n_output; ++k) {
      const std::string u = unit_suffix(info.output_units[k]);
      std::printf("  %s: mean |e| %.6f%s per step, IAE %.3f%s*s\n", printable(info.output_names[k]).c_str(),
                  t.steps ? t.output_abs_error[k] / t.steps : 0.0, u.c_str(),
                  t.output_abs_error[k] * info.sample_time_s, u.c_str());
    }
  std::printf("trajectory written to %s%s\n", o.out.c_str(), replaced_note(out).c_str());
}

void run_simulate(const SimulateOptions &o) {
  OutputFile out{o.out, o.out_given};
  claim_output(out, o.force, "--out");
  install_stop_handlers();  // before the plant is opened
  auto session = open_session(load_manifest(o), o);
  if (!o.checkpoint.empty()) load_learner_from_checkpoint(*session, o.checkpoint);
  const PlantInfo &info = session->plant().info();
  const TrackingPlan plan = simulate_plan(*session, o);  // before the plant is driven
  std::string csv = trajectory_header(info, session->task().integral_error);
  const TrackingTotals totals = track(*session, plan, o.seed, csv);
  write_file_atomic(o.out, csv);
  if (o.json)
    print_json(simulate_json(o, plan, totals, info));
  else
    print_simulate_text(o, plan, totals, info, out);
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
  else if (o.resume)  // not an error: a job array's first attempt resumes nothing
    default_logger().log(
        AIDRL_LOG_WARNING, "train",
        "--resume: run folder '" + o.out + "' holds no checkpoint yet, so training starts at step 0");
  ProgressDisplay progress(o.no_progress, session->plant().info());
  TrainOutcome outcome = trainer.run(&progress);
  progress.finish();

  std::optional<EvalResult> prior_eval;
  // Not after a stop: the user asked for the run to end, not for more runs.
  if (session->prior() != nullptr && !outcome.stopped) prior_eval = evaluate_prior_alone(*session);
  const TrainProgress &p = outcome.progress;
  const double rate = p.train_seconds > 0 ? static_cast<double>(p.steps) / p.train_seconds : 0.0;
  if (o.json) {
    nlohmann::json j = eval_json(p.last_eval, session->plant().info());
    j["manifest"] = o.manifest;
    j["out"] = o.out;
    j["seed"] = session->seed();
    j["steps"] = p.steps;
    j["updates"] = p.updates;
    j["steps_per_second"] = rate;
    j["completed"] = outcome.completed;
    j["checkpoint"] = outcome.final_checkpoint;
    if (prior_eval) j["prior"] = eval_json(*prior_eval, session->plant().info());
    print_json(j);
  } else {
    std::printf("%s: trained %llu steps (%llu updates, %.0f steps/s) with seed %llu\n", o.manifest.c_str(),
                static_cast<unsigned long long>(p.steps), static_cast<unsigned long long>(p.updates), rate,
                static_cast<unsigned long long>(session->seed()));
    std::printf("  learner:     %s\n", eval_text(p.last_eval, session->plant().info()).c_str());
    if (prior_eval)
      std::printf("  prior alone: %s\n", eval_text(*prior_eval, session->plant().info()).c_str());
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
      ->check(input_file("checkpoint"));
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
      app.add_subcommand("simulate", "A tracking run ([tracking]: set points held in turn), written as CSV");
  add_manifest_options(*simulate_cmd, *so);
  simulate_cmd->add_option(
      "--setpoints", so->setpoints,
      "Set points held in turn, comma-separated; with several outputs one list per output, "
      "separated by ';' (e.g. '1,2;3,4'); default: the manifest's [tracking] setpoints");
  simulate_cmd
      ->add_option("--steps-each", so->steps_each,
                   "Samples per set point (default: [tracking] steps_each, else [task] episode_steps)")
      ->check(whole_number(1, INT_MAX, "POSITIVE"));
  simulate_cmd->add_option(
      "--initial,--x0", so->initial,
      "Start state, comma-separated, one value per state (default: [tracking] start_state, "
      "else the plant's nominal start state; a real-time plant starts where it is)");
  simulate_cmd->add_option("--checkpoint", so->checkpoint, "Load the learner from this checkpoint")
      ->check(input_file("checkpoint"));
  CLI::Option *out_opt =
      simulate_cmd
          ->add_option(
              "--out", so->out,
              "CSV file to write; an existing file at the default path is not replaced without --force, a path given "
              "here is")
          ->capture_default_str();
  simulate_cmd->add_flag("--force", so->force, "Replace an existing file at the default --out path");
  simulate_cmd->add_option("--seed", so->seed, "Seed of plant noise")
      ->check(whole_number(0, UINT64_MAX, "NONNEGATIVE"))
      ->capture_default_str();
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
      ->check(whole_number(0, LLONG_MAX, "NONNEGATIVE"));
  train_cmd->add_option("--steps", to->steps, "Environment steps (overrides [training] total_steps)")
      ->check(whole_number(0, LLONG_MAX, "NONNEGATIVE"));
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
