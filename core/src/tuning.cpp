#include <aidrl/core/errors.hpp>
#include <aidrl/core/random.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/tuning.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace aidrl {

namespace {

// The C callbacks of aidrl_tuning_plant over a core Plant: exceptions stop
// here. A stop request refuses the next sample, so a tuner that does not
// poll the host's stop flag still ends within one sample.
struct LentPlant {
  Plant *plant;
  const StopFlag *stop;
  std::string error;
};

aidrl_status lent_reset(void *ctx, uint64_t seed, const double *x0, double *x, double *y) {
  auto *lp = static_cast<LentPlant *>(ctx);
  try {
    throw_if_stop_requested(lp->stop, "while tuning: no further episode started");
    lp->plant->reset(seed, x0, x, y);
    return AIDRL_OK;
  } catch (const PluginCallError &e) {
    lp->error = e.what();
    return e.status();
  } catch (const StopRequested &e) {
    lp->error = e.what();
    return AIDRL_E_DISCARD;
  } catch (const std::exception &e) {
    lp->error = e.what();
    return AIDRL_E_INTERNAL;
  }
}

aidrl_status lent_step(void *ctx, const double *u, double *x, double *y, double *u_applied) {
  auto *lp = static_cast<LentPlant *>(ctx);
  try {
    throw_if_stop_requested(lp->stop, "while tuning: no further sample taken");
    lp->plant->step(u, x, y, u_applied);
    return AIDRL_OK;
  } catch (const PluginCallError &e) {
    lp->error = e.what();
    return e.status();
  } catch (const StopRequested &e) {
    lp->error = e.what();
    return AIDRL_E_DISCARD;
  } catch (const std::exception &e) {
    lp->error = e.what();
    return AIDRL_E_INTERNAL;
  }
}

// get_param(name), or nothing when the prior does not report it (not
// every REAL parameter is reported, e.g. bounds of the search).
std::optional<double> reported(Prior &prior, const std::string &name) {
  try {
    return prior.get_param(name);
  } catch (const PluginCallError &) {
    return std::nullopt;
  }
}

// The elements "name[0]", "name[1]", ... the prior reports of a list
// parameter: up to the longer of the manifest's list and one per input
// (a single value broadcasts to every loop), stopping at the first refused.
std::vector<double> reported_list(Session &s, const aidrl_param_info &p) {
  const ParamSet *given = s.prior_params();
  const std::size_t given_size = given != nullptr && given->has(p.name) ? given->list(p.name).size() : 0;
  const std::size_t most = std::max<std::size_t>(given_size, s.plant().info().n_input);
  std::vector<double> values;
  for (std::size_t k = 0; k < most; ++k) {
    const std::optional<double> v = reported(*s.prior(), std::string(p.name) + "[" + std::to_string(k) + "]");
    if (!v) break;
    values.push_back(*v);
  }
  return values;
}

PriorValues prior_values(Session &s) {
  PriorValues out;
  for (const aidrl_param_info *p : s.prior()->library().schema().params) {
    if (p->type == AIDRL_PARAM_REAL) {
      if (const std::optional<double> v = reported(*s.prior(), p->name)) out[p->name] = {*v};
    } else if (p->type == AIDRL_PARAM_REAL_LIST) {
      std::vector<double> values = reported_list(s, *p);
      if (!values.empty()) out[p->name] = std::move(values);
    }
  }
  return out;
}

// The prior alone on the tuning episodes: mean |e| per step summed over
// outputs, and per output.
struct TuningCost {
  double summed = 0;
  std::vector<double> per_output;
};

TuningCost tuning_cost(Plant &plant, Session &s, const std::vector<EvalEpisode> &episodes, int steps) {
  ClosedLoop loop(plant, s.prior(), nullptr, s.task());
  const EvalResult r = evaluate(loop, episodes, steps, 0, s.stop_flag());
  TuningCost cost{r.abs_error_spread.mean, {}};
  for (const Spread &output : r.output_abs_error_spread) cost.per_output.push_back(output.mean);
  return cost;
}

// "n_state = 2, n_output = 1, n_input = 1".
std::string sizes_text(const PlantInfo &info) {
  return "n_state = " + std::to_string(info.n_state) + ", n_output = " + std::to_string(info.n_output) +
         ", n_input = " + std::to_string(info.n_input);
}

// The plant the prior is tuned on: [prior.tuning_plant], else the plant
// itself when it is a simulator. Throws ManifestError otherwise, or when the
// two plants' sizes differ.
Plant &tuning_plant_of(Session &s) {
  Plant *plant = s.tuning_plant();
  if (plant == nullptr) {
    if (!s.plant().info().simulator)
      throw ManifestError(s.manifest().path() + ": plant '" + s.plant().library().name() +
                          "' is a real-time device; name a simulation model of it to tune on in "
                          "[prior.tuning_plant] (its plugin and parameters)");
    plant = &s.plant();
  }
  const PlantInfo &info = plant->info(), &real = s.plant().info();
  if (info.n_state != real.n_state || info.n_output != real.n_output || info.n_input != real.n_input)
    throw ManifestError(s.manifest().path() + ": [prior.tuning_plant] '" + plant->library().name() +
                        "' has " + sizes_text(info) + ", but [plant] '" + s.plant().library().name() +
                        "' has " + sizes_text(real) + "; tune on a model of the same plant");
  return *plant;
}

// The tuning episodes, and their set points and initial states laid out
// episode after episode for aidrl_tuning_plant.
struct TuningEpisodes {
  std::vector<EvalEpisode> episodes;
  std::vector<double> setpoints, initial;
};

// n episodes drawn like training episodes, from the tuning generator.
TuningEpisodes draw_tuning_episodes(Random &rng, std::size_t n, const Task &task, const PlantInfo &info) {
  TuningEpisodes t;
  t.episodes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    EvalEpisode &e = t.episodes[i];
    e.index = static_cast<int>(i);
    for (uint32_t j = 0; j < info.n_output; ++j)
      e.setpoint.push_back(rng.uniform(task.setpoint_min[j], task.setpoint_max[j]));
    for (uint32_t k = 0; k < info.n_state; ++k)
      e.initial.push_back(rng.uniform(task.initial_min[k], task.initial_max[k]));
    t.setpoints.insert(t.setpoints.end(), e.setpoint.begin(), e.setpoint.end());
    t.initial.insert(t.initial.end(), e.initial.begin(), e.initial.end());
  }
  return t;
}

// Lends the plant to the prior's tune(); a plant failure inside it is
// added to the prior's error. Throws StopRequested when a stop cut it short.
void run_tuner(Session &s, Plant &plant, TuningEpisodes &t, int steps, uint64_t seed) {
  LentPlant lent{&plant, s.stop_flag(), {}};
  aidrl_tuning_plant tp{};
  tp.struct_size = sizeof tp;
  tp.ctx = &lent;
  tp.info = plant.info().raw;
  tp.reset = &lent_reset;
  tp.step = &lent_step;
  tp.n_episodes = static_cast<uint32_t>(t.episodes.size());
  tp.episode_steps = static_cast<uint32_t>(steps);
  tp.setpoints = t.setpoints.data();
  tp.initial_states = t.initial.data();
  tp.seed = seed;
  try {
    s.prior()->tune(tp);
  } catch (const PluginCallError &e) {
    throw_if_stop_requested(s.stop_flag(), "while tuning the prior; nothing written");
    // The plant's own message already names it ("plant 'x': step failed
    // ..."), so it is added as the cause, not labelled a second time.
    if (!lent.error.empty())
      throw PluginCallError(e.status(), std::string(e.what()) + " (caused by " + lent.error + ")");
    throw;
  }
  // A tuner that polls the stop flag returns its best point so far: not
  // the tuned gains the manifest would claim.
  throw_if_stop_requested(s.stop_flag(), "while tuning the prior; nothing written");
}

}  // namespace

TuneReport tune_prior(Session &s) {
  if (s.prior() == nullptr) throw ManifestError(s.manifest().path() + ": tuning needs a [prior] section");
  if (!s.prior()->can_tune())
    throw PluginCallError(AIDRL_E_UNSUPPORTED,
                          "prior '" + s.prior()->library().name() +
                              "' has no tuning; use a prior that can be tuned, e.g. pi_controller");
  Plant &plant = tuning_plant_of(s);
  const ParamSet &t = s.tuning();
  const int steps =
      t.integer("episode_steps") > 0 ? static_cast<int>(t.integer("episode_steps")) : s.task().episode_steps;
  const auto n = static_cast<std::size_t>(t.integer("episodes"));
  // Episodes drawn like training episodes, from their own seeded generator.
  Random rng(static_cast<uint64_t>(t.integer("seed")));
  TuningEpisodes episodes = draw_tuning_episodes(rng, n, s.task(), plant.info());

  TuneReport report;
  report.plant_name = plant.library().name();
  report.before = prior_values(s);
  const TuningCost before = tuning_cost(plant, s, episodes.episodes, steps);
  report.cost_before = before.summed;
  report.output_cost_before = before.per_output;
  if (s.plant().info().simulator) report.eval_before = s.evaluate();
  run_tuner(s, plant, episodes, steps, rng.bits());
  report.after = prior_values(s);
  const TuningCost after = tuning_cost(plant, s, episodes.episodes, steps);
  report.cost_after = after.summed;
  report.output_cost_after = after.per_output;
  if (s.plant().info().simulator) report.eval_after = s.evaluate();
  return report;
}

}  // namespace aidrl
