#pragma once
/**
 * @file sph_system.h
 * The weakly compressible SPH model of the seed paper (eqs. 1-7) on a set of
 * fluid and wall particles: evaluation of the right-hand sides, time
 * integration, stable time step. Knows nothing of the dam-break geometry,
 * probes or files (those are in SphSolver), nor of MPI.
 *
 * Order of passes in one evaluation (SWIFT-style, written down):
 *   1. (re)build the pair list if a particle moved more than skin/2
 *   2. EOS: fluid pressure from density, eq. (5)
 *   3. wall pass: pressure, density and no-slip ghost velocity of every wall
 *      particle from its fluid neighbours (Adami et al. 2012)
 *   4. fluid pass: momentum eq. (3) with gravity, continuity eq. (4) with
 *      delta-SPH density diffusion, and the velocity gradient that gives the
 *      Smagorinsky viscosity eqs. (6)-(7) used by the next evaluation
 * One evaluation per time step with the leapfrog, two with symplectic Euler
 * (it needs the density rate at the updated velocity; docs/theory.md).
 */
#include <iosfwd>
#include <limits>

#include "common/run_parameters.h"
#include "sph/eos.h"
#include "sph/kernel.h"
#include "sph/neighbour_list.h"
#include "sph/particles.h"

namespace tsunamix::sph
{
  /// Wall-clock seconds per stage, accumulated.
  struct StageTimes
  {
    double neighbour_search = 0;
    double wall             = 0;
    double fluid            = 0;
    double integrate        = 0;
    double probes           = 0;
    double output           = 0;
  };

  template <int dim>
  class SphSystem
  {
  public:
    SphSystem(const SphParameters &parameters, double particle_spacing);

    /// Take ownership of the particles and evaluate the initial right-hand sides.
    void initialise(ParticleSet<dim> particles);

    /// Stable step from the last evaluation (acoustic, force and viscous limits).
    double stable_time_step() const;

    /// One step of the chosen integrator; ends with one evaluation.
    void step(double dt);

    /// Right-hand sides at the current state (x, v, rho): fills a, drho, p, nu_les.
    void evaluate();

    ParticleSet<dim>       &particles() { return P; }
    const ParticleSet<dim> &particles() const { return P; }
    const NeighbourList<dim> &neighbour_list() const { return list; }
    const WendlandKernel<dim> &kernel() const { return W; }
    const TaitEOS             &eos() const { return eos_; }

    /// Fluid particles with x > outflow_x leave (open channel end).
    double outflow_x = std::numeric_limits<double>::infinity();
    /// Fluid particles outside this box are "escaping" -> NumericalFailure.
    Vec<dim> box_low, box_high;

    double outflow_mass = 0;           ///< kg (2D: kg/m) that left through outflow_x
    unsigned long long interactions = 0; ///< pairs within 2 l evaluated, total
    unsigned long long particle_updates = 0;
    StageTimes times;

    double max_speed() const { return v_max; }

    /// Exact state (particles, pair list, derived maxima) for bitwise restart.
    void save(std::ostream &out) const;
    void load(std::istream &in);

  private:
    void wall_pass();
    void fluid_pass();
    void prepare_pair_data();
    void drift(double dt, const std::array<std::vector<double>, dim> &velocity);
    void rebuild_if_needed();

    SphParameters       prm;
    double              dx;
    WendlandKernel<dim> W;
    TaitEOS             eos_;
    double              eta2;  ///< eta^2 = 0.01 l^2 in the viscous term of eq. (3)
    double              skin;
    ParticleSet<dim>    P;
    NeighbourList<dim>  list;

    double v_max = 0, a_max = 0, nu_max = 0;
    std::vector<double> nu_next;
    std::vector<double> pr, vol, m_eff, nu_eff, is_fluid; ///< per-particle pair factors
    unsigned long long last_fluid_count = 0;
  };

  extern template class SphSystem<2>;
  extern template class SphSystem<3>;
} // namespace tsunamix::sph
