// What an experiment writes into its folders besides a trainer's files:
// run.json in each unit's run folder (its settings and how it ended, to skip,
// resume or refuse it later) and baseline.json in each baseline's folder.
#pragma once

#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/experiment.hpp>

#include <string>

namespace aidrl::detail {

/// Writes the unit's run.json with status "running", "finished" or
/// "interrupted" (atomically), and the plant's signals: "outputs" and
/// "inputs" ([{"name", "unit"}]), "output_unit" and "input_unit" (the common
/// unit, or "mixed"). Without plant, the signals of the run.json already
/// there are kept.
void write_run_info(const ExperimentSpec &spec, const ExperimentUnit &unit, const std::string &status,
                    const PlantInfo *plant = nullptr);

/// Writes the unit's run.json with status "failed" and the error.
void write_failed_run_info(const ExperimentSpec &spec, const ExperimentUnit &unit, const std::string &error);

/// Throws Error if the unit's folder holds a run.json made with other
/// settings (manifest, seed, steps, schedule, overrides), DataError if that
/// file is not readable JSON; a folder without one passes.
void check_same_settings(const ExperimentSpec &spec, const ExperimentUnit &unit);

/// Whether the unit's run has finished: its folder holds final.ckpt.
bool unit_finished(const ExperimentUnit &unit);

/// Writes baseline.json (the baseline's evaluation) into its folder dir;
/// with plant, also its units and, with several outputs, each output's
/// figures ("outputs").
void write_baseline_result(const std::string &dir, const ExperimentBaseline &baseline,
                           const EvalResult &result, const PlantInfo *plant = nullptr);

}  // namespace aidrl::detail
