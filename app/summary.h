#pragma once
/**
 * @file summary.h
 * summary.json (docs/user_guide.md, Output directory): the run's end state, arrivals, mass ledger,
 * sizes and throughput, from the solver's face and the driver's state.
 */
#include <nlohmann/json.hpp>

#include "app/checkpoint_file.h"
#include "common/run_parameters.h"

namespace tsunamix
{
  class Solver;
}

namespace tsunamix::app
{
  /// @p v, or null where it is not finite (JSON has no NaN).
  nlohmann::json null_or(double v);

  /// The summary of a finished run; @p structures: the structures' peaks
  /// and design checks (structure_report.h).
  nlohmann::json make_summary(Solver &solver, const RunParameters &prm, const DriverState &state,
                              int n_ranks, double setup_seconds,
                              const nlohmann::json &structures);
} // namespace tsunamix::app
