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
#include "coupling/overlap.h"
#include "sph/sph_solver.h"
#include "sph/structures.h"
#include "swe/swe_solver.h"

namespace tsunamix::coupling
{
  /// Turns subsection Structures into the SPH's lattice sites for the run
  /// parameters it is given (geometry/structure_geometry.h).
  using StructureSiteMaker = std::function<sph::StructureSites(const RunParameters &)>;

  /// The coupled solver on @p world: each solver runs on all its ranks, on
  /// its own duplicate of @p world, decomposed its own way. @p overlap is
  /// the run's (Overlap::from(prm), read once). Checks the coupling
  /// parameters (InputError names the parameter or file; a Gmsh mesh,
  /// SWE/Mesh file, is refused). Structures (if any) are made by @p sites
  /// for the SPH's own parameters and must lie downstream of the overlap.
  std::unique_ptr<Solver> make_solver(const RunParameters &prm, MPI_Comm world,
                                      const Overlap &overlap, const StructureSiteMaker &sites = {});

  /// The coupling schedule (docs/coupling.md §3) around two solvers built
  /// for swe_parameters() and sph_parameters() (or fakes of them: the unit
  /// tests), each reached through its coupling face.
  std::unique_ptr<Solver> couple(const RunParameters &prm, const Overlap &overlap,
                                 std::unique_ptr<swe::CouplableSolver> swe,
                                 std::unique_ptr<sph::CouplableSolver> sph);

  /// The SWE's and the SPH's own run parameters in coupled mode (for
  /// tests and docs): the SWE over [-L, x_R] with a weak exterior-state
  /// boundary at x_R, the SPH over [x_i, Channel length] with an inlet at x_i.
  RunParameters swe_parameters(const RunParameters &prm, const Overlap &overlap);
  RunParameters sph_parameters(const RunParameters &prm, const Overlap &overlap);
} // namespace tsunamix::coupling
