#pragma once
/**
 * @file sph_solver.h
 * The SPH solver behind the common Solver face: dam-break set-up, the SPH
 * system, its probes (sph/probes.h), field output and checkpoints. The
 * factory is the only thing the driver needs.
 */
#include <mpi.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "common/run_parameters.h"
#include "common/solver.h"
#include "sph/structures.h"

namespace tsunamix::sph
{
  /**
   * What the two-way coupling (coupling/) needs of the SPH besides the
   * Solver face; the SPH solver implements it (CouplableSolver).
   */
  class CouplingFace
  {
  public:
    virtual ~CouplingFace() = default;
    /// What the inlet imposes of the source's state (docs/coupling.md §3.2):
    /// discharge: q = h U, its depth from the outgoing invariant of the fluid
    /// (the SPH receives exactly the discharge it is given); characteristic:
    /// the incoming invariant U + 2 sqrt(g h) only; state: depth and
    /// discharge both (the fluid's outgoing invariant is not read: the
    /// source, the SWE over the overlap, carries the SPH's downstream state).
    /// Supercritical inflow imposes both either way.
    enum class InletImposes
    {
      discharge,
      characteristic,
      state
    };
    /// (h, U): depth and depth-mean velocity the inlet's prescribed state
    /// takes at time t, replacing the Inflow section's constants.
    using Source = std::function<std::array<double, 2>(double t)>;
    virtual void set_inflow_source(Source source, InletImposes imposes) = 0;
    /// Sections sampled at the start of every step (with the open
    /// boundaries' own stations, one gather).
    virtual void set_coupling_stations(const std::vector<double> &x) = 0;
    /// Time means of (h, q) at the coupling stations since the last call
    /// (the step-length-weighted sum over the steps taken); resets them.
    /// Empty means (no step taken) give the current section.
    virtual std::vector<std::array<double, 2>> take_station_means() = 0;
  };

  /// The SPH solver's two faces in one type: the coupling drives it
  /// through both without a cast.
  class CouplableSolver : public Solver, public CouplingFace
  {
  };

  /// The SPH solver on @p comm (all ranks of it take part in every call),
  /// with the lattice sites of the structures (geometry/structure_geometry.h).
  std::unique_ptr<CouplableSolver> make_solver(const RunParameters &prm,
                                               MPI_Comm comm = MPI_COMM_WORLD,
                                               StructureSites structures = {});
} // namespace tsunamix::sph
