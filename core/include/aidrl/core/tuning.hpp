/// @file tuning.hpp
/// Tuning a prior on a simulation plant: the host lends the prior a plant
/// (the manifest's own when it is a simulator, else [prior.tuning_plant])
/// and a fixed, seeded set of episodes drawn like training episodes.
#pragma once

#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/session.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace aidrl {

/// The prior's values that get_param() reports, by parameter name: one
/// element for a REAL parameter, one per element for a REAL_LIST parameter
/// (read as "name[k]"; for a prior with one loop per input, element k is
/// loop k).
using PriorValues = std::map<std::string, std::vector<double>>;

/// What a tuning run did.
struct TuneReport {
  PriorValues before;      ///< the prior's values before
  PriorValues after;       ///< ... and after tuning
  double cost_before = 0;  ///< mean |e| per step on the tuning episodes, summed over outputs
  double cost_after = 0;
  std::vector<double> output_cost_before;  ///< [output]: its mean |e| per step on the tuning episodes
  std::vector<double> output_cost_after;
  std::optional<EvalResult> eval_before;  ///< on the fixed evaluation set (simulator plants)
  std::optional<EvalResult> eval_after;
  std::string plant_name;  ///< the plant tuned on
};

/// Tunes the session's prior: one tune() call, in which a prior with several
/// loops tunes them all together. Throws PluginCallError (e.g. the prior has
/// no tune()), ManifestError (no simulation plant to tune on).
TuneReport tune_prior(Session &session);

}  // namespace aidrl
