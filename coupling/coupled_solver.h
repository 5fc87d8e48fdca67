#pragma once
/**
 * @file coupled_solver.h
 * The two-way coupled mode (Mode = coupled, docs/coupling.md): the deal.II
 * SWE solver over the reservoir and the upstream channel, the SPH solver
 * downstream of the interface, exchanging depth and discharge across the
 * overlap (coupling/overlap.h). It shows the same Solver face as the two
 * solvers, so the driver runs one time loop for every mode. No deal.II and
 * no CGAL here.
 */
#include <mpi.h>

#include <functional>
#include <memory>

#include "common/run_parameters.h"
#include "common/solver.h"
#include "sph/structures.h"

namespace tsunamix::coupling
{
  /// Turns subsection Structures into the SPH's lattice sites for the run
  /// parameters it is given (app/structure_geometry.h: CGAL stays in app/).
  using StructureSiteMaker = std::function<sph::StructureSites(const RunParameters &)>;

  /// The coupled solver on @p world: each solver runs on all its ranks, on
  /// its own duplicate of @p world, decomposed its own way. Checks the
  /// coupling parameters (InputError names the parameter or file).
  /// Structures (if any) are made by @p sites for the SPH's own parameters
  /// and must lie downstream of the overlap.
  std::unique_ptr<Solver> make_solver(const RunParameters &prm, MPI_Comm world,
                                      const StructureSiteMaker &sites = {});

  /// The SWE's and the SPH's own run parameters in coupled mode (for
  /// tests and docs): the SWE over [-L, x_R] with a weak exterior-state
  /// boundary at x_R, the SPH over [x_i, Channel length] with an inlet at x_i.
  RunParameters swe_parameters(const RunParameters &prm);
  RunParameters sph_parameters(const RunParameters &prm);
} // namespace tsunamix::coupling
