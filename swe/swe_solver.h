#pragma once
/**
 * @file swe_solver.h
 * Factory of the deal.II shallow-water solver (issue 3, docs/swe.md).
 * Deliberately free of deal.II headers: the driver and the coupling include
 * only this.
 */
#include <mpi.h>

#include <memory>

#include "common/run_parameters.h"
#include "common/solver.h"

namespace tsunamix::swe
{
  /**
   * The SWE solver for @p prm (Mode = swe, Dimension = 1 or 2) on @p comm.
   * Checks the SWE parameters and throws InputError naming the parameter
   * (unknown boundary type, bad cell size, negative depth, ...). Every
   * member of the returned Solver is collective over @p comm, including
   * save_checkpoint (rank 0's stream receives the whole state).
   */
  std::unique_ptr<Solver> make_solver(const RunParameters &prm, MPI_Comm comm);

  /**
   * The SWE-specific face a coupling drives: the state imposed on the
   * boundaries of type "state" (docs/swe.md §3).
   */
  class PrescribedStateBoundary
  {
  public:
    virtual ~PrescribedStateBoundary() = default;
    /// Depth @p h (m) and velocity @p u (m/s, along x) imposed from the next stage on.
    virtual void set_boundary_state(double h, double u) = 0;
  };
} // namespace tsunamix::swe
