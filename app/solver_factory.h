#pragma once
/**
 * @file solver_factory.h
 * The solver of a run's mode (sph, swe, coupled) and, before it is made,
 * its size: what the machine cannot hold is refused before anything is
 * allocated.
 */
#include <memory>
#include <optional>
#include <string>

#include "common/run_parameters.h"
#include "common/solver.h"
#include "coupling/overlap.h"

namespace tsunamix::app
{
  /// What a run will hold, estimated from the parameters before anything
  /// is allocated (user guide, "Size of a run").
  struct SizeEstimate
  {
    double particles = 0, cells = 0; ///< at most, over the run
    double bytes_per_node = 0;       ///< with every rank of this node
    double available = 0;            ///< bytes the node has available now (0: unknown)
    /// "N particles, M cells, about X MiB on this node of Y MiB available"
    std::string describe() const;
  };

  /// Coupled mode: the overlap, read and checked once per run (the size
  /// estimate and the solver take it); empty in the other modes.
  std::optional<coupling::Overlap> run_overlap(const RunParameters &prm);

  /// The estimate of each solver of the mode, summed. Collective on MPI_COMM_WORLD.
  SizeEstimate estimate_size(const RunParameters &prm,
                             const std::optional<coupling::Overlap> &overlap);

  /// The solver of @p prm's mode on MPI_COMM_WORLD (@p n_ranks ranks);
  /// InputError where this build or this rank count cannot run it.
  std::unique_ptr<Solver> make_solver(const RunParameters &prm, int n_ranks,
                                      const std::optional<coupling::Overlap> &overlap);
} // namespace tsunamix::app
