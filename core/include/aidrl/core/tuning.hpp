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

namespace aidrl {

/// What a tuning run did.
struct TuneReport {
  std::map<std::string, double> before;  ///< the prior's REAL parameters before
  std::map<std::string, double> after;   ///< ... and after tuning
  double cost_before = 0;                ///< mean |e| per step on the tuning episodes
  double cost_after = 0;
  std::optional<EvalResult> eval_before;  ///< on the fixed evaluation set (simulator plants)
  std::optional<EvalResult> eval_after;
  std::string plant_name;  ///< the plant tuned on
};

/// Tunes the session's prior. Throws PluginCallError (e.g. the prior has no
/// tune()), ManifestError (no simulation plant to tune on).
TuneReport tune_prior(Session &session);

}  // namespace aidrl
