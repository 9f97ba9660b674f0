/// @file tracking.hpp
/// Tracking runs: set points held in turn from a start state, the run that
/// `aidrl simulate`, the report's tracking plot and an experiment's
/// tracking figures share. The plan comes from a manifest's [tracking]
/// section; what the section leaves out comes from the plant, so a new
/// plant gets a sensible run without one (docs/manifest-reference.md).
#pragma once

#include <aidrl/core/closed_loop.hpp>
#include <aidrl/core/logging.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/params.hpp>
#include <aidrl/core/task.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace aidrl {

/// Set points held in turn from a start state.
struct TrackingPlan {
  std::vector<std::vector<double>> setpoints;  ///< [segment][output]
  int steps_each = 0;                          ///< samples per segment
  std::vector<double> start_state;             ///< n_state; empty: measured (real-time plant)
  std::string start_description;  ///< e.g. "the plant's nominal start state (x1 = 0 cm, x2 = 0 cm)"
  int total_steps() const;
};

/// The fractions of each output's nominal range the default set points sit
/// at, in order (2, 6, 9, 4, 1 cm on the double tank's [0, 10] cm).
const std::vector<double> &default_setpoint_fractions();

/// The schema of the [tracking] section (for its documentation and its
/// scalar keys; `setpoints` and `start_state` are read by tracking_plan,
/// which also takes a list of lists for several outputs).
const Schema &tracking_schema();

/// The plan of a manifest's [tracking] section, defaults from the plant:
/// set points at the fractions 0.2, 0.6, 0.9, 0.4, 0.1 of each output's
/// nominal range (2, 6, 9, 4, 1 cm on the double tank), steps_each =
/// [task] episode_steps, start = info.state_start (or the middle of the
/// state range). Errors: ManifestError with file, line and key.
TrackingPlan tracking_plan(const Manifest &m, const PlantInfo &plant, const Task &task);
/// The plan of a manifest without a [tracking] section.
TrackingPlan default_tracking_plan(const PlantInfo &plant, const Task &task);

/// The plant's nominal start state with its names and units, e.g.
/// "the plant's nominal start state (x1 = 0 cm, x2 = 0 cm)".
std::string describe_start_state(const PlantInfo &plant, const std::vector<double> &state,
                                 const std::string &what);

/// The plan as the lines of a resolved [tracking] section (every value
/// explicit; no start_state for a plant that starts where it is), so a run
/// folder's manifest.toml records the tracking run its report shows.
std::string tracking_toml(const TrackingPlan &plan, const PlantInfo &plant);

/// One sample of a tracking run, as the callback sees it.
struct TrackingSample {
  int step = 0;             ///< 0: the start; then 1 .. total_steps()
  std::size_t segment = 0;  ///< index into plan.setpoints
  double reward = 0.0;      ///< of the step (0 at the start)
};

/// Called after the start (step 0) and after each step; the loop holds the
/// signals (x, y, r, u_applied, u_prior, z, observation).
using TrackingCallback = std::function<void(const ClosedLoop &, const TrackingSample &)>;

/// Runs the plan on loop (seed: plant noise), calls on_sample after the
/// start (step 0) and after each step; throws StopRequested on a stop.
/// An empty start_state lets the plant choose (measured, on a real-time
/// plant). Throws Error when the plan does not fit the plant.
void run_tracking(ClosedLoop &loop, const PlantInfo &plant, const TrackingPlan &plan, uint64_t seed,
                  const StopFlag *stop, const TrackingCallback &on_sample);

}  // namespace aidrl
