#pragma once
/**
 * @file swe_solver.h
 * Factory of the deal.II shallow-water solver (docs/swe.md).
 * Deliberately free of deal.II headers: the driver and the coupling include
 * only this.
 */
#include <mpi.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/run_parameters.h"
#include "common/solver.h"

namespace tsunamix::swe
{
  /**
   * Plan-view footprint of the structures (Structures, Mode = swe, 2D). The
   * generated 2D mesh leaves out every cell whose centre lies in a
   * structure's base: the structure is a hole whose faces are walls (no
   * flux) with boundary id structure_boundary_id(k), and its load is the
   * depth-integrated pressure on them (docs/swe.md §4). The driver builds it
   * from the CGAL geometry (geometry/structure_geometry.h), so this library needs
   * no CGAL.
   */
  struct SolidFootprint
  {
    /// the structure (0-based, in the order of Structures/Files) whose base holds (x, y), or -1
    std::function<int(double x, double y)> body;
    std::vector<std::string>               names;
    std::vector<std::array<double, 6>>     boxes; ///< (x, y, z) lowest, then highest, m
    explicit operator bool() const { return static_cast<bool>(body); }
  };

  /// Boundary id of the wall faces of structure @p k's hole (2D SWE).
  constexpr int structure_boundary_id(const int k) { return 10 + k; }

  /// Boundary ids of the generated meshes (and physical curves of a Gmsh
  /// mesh): 1 = upstream end x = -L, 2 = downstream end, 0 = side walls.
  constexpr int upstream_boundary_id = 1, downstream_boundary_id = 2;

  /**
   * The SWE-specific face a coupling drives (docs/swe.md §3): the exterior
   * state of the boundaries of type "state", per boundary id and as a
   * function of time and position, evaluated at the start of every
   * Runge-Kutta stage; and the exact mass ledgers the coupling needs.
   */
  class PrescribedStateBoundary
  {
  public:
    virtual ~PrescribedStateBoundary() = default;
    /// (h, u_x, u_y) outside the boundary at time t and point (x, y).
    using ExteriorFunction = std::function<std::array<double, 3>(double t, double x, double y)>;
    /// The exterior state of boundary @p id from the next stage on.
    virtual void set_exterior_state(int id, ExteriorFunction f) = 0;
    /// Volume (m^dim; 1D: m^2) that left through boundary @p id since t = 0,
    /// negative when it came in; an exact (order-independent) sum. Collective.
    virtual double boundary_outflow(int id) const = 0;
    /// sum_i m_i h_i w(x_i, y_i) over the nodes, exact sum. Collective.
    virtual double weighted_volume(const std::function<double(double, double)> &w) const = 0;
  };

  /// The SWE solver's two faces in one type: the coupling drives it
  /// through both without a cast.
  class CouplableSolver : public Solver, public PrescribedStateBoundary
  {
  };

  /**
   * The SWE solver for @p prm (Mode = swe, Dimension = 1 or 2) on @p comm.
   * Checks the SWE parameters and throws InputError naming the parameter
   * (unknown boundary type, bad cell size, negative depth, ...). Every
   * member of the returned Solver is collective over @p comm, including
   * save_checkpoint (rank 0's stream receives the whole state).
   */
  std::unique_ptr<CouplableSolver> make_solver(const RunParameters &prm, MPI_Comm comm,
                                               SolidFootprint solid = {});
} // namespace tsunamix::swe
