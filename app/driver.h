#pragma once
/**
 * @file driver.h
 * The run driver: one time loop for every mode. It owns the output
 * directory (docs/user_guide.md, Output directory), progress and signals, and orchestrates the
 * units that do the rest: the solver factory and size estimate
 * (solver_factory.h), the recordings (recorder.h: gauges, arrival times,
 * front, profile, velocity profiles, checkpoints through
 * checkpoint_file.h), the structures' report (structure_report.h),
 * summary.json (summary.h) and log.txt (run_log.h); the solvers only
 * answer through the Solver face.
 */
#include <string>
#include <vector>

#include "common/run_parameters.h"

namespace tsunamix
{
  struct RunOptions
  {
    std::string              case_file;
    std::string              output_directory; ///< -o (overrides Output/Directory)
    std::vector<std::string> overrides;        ///< -s
    bool                     overwrite = false;
    std::string              resume;           ///< DIR/checkpoint
    long                     stop_after_steps = 0; ///< testing aid: act as on SIGTERM after N steps
  };

  /// Run a case; returns the process exit code (throws InputError / NumericalFailure).
  int run_case(const RunOptions &options);
} // namespace tsunamix
