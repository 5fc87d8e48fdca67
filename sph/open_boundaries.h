#pragma once
/**
 * @file open_boundaries.h
 * The open ends of one SPH system's domain (docs/theory.md, "Open
 * boundaries"): the sink beyond outflow_x, the inlet and outlet buffers
 * (open_boundary.h: one boundary's geometry and state) with the motion of
 * their particles, the births and the fluid <-> buffer transitions, and the
 * ledger of the mass that crossed them. SphSystem holds one and calls it
 * after every drift (pass()) and at every rebuild (take_pending(),
 * absorb_overlapped_fluid()).
 */
#include <mpi.h>

#include <limits>
#include <vector>

#include "common/exact_sum.h"
#include "common/run_parameters.h"
#include "sph/eos.h"
#include "sph/neighbour_list.h"
#include "sph/open_boundary.h"
#include "sph/particles.h"

namespace tsunamix::sph
{
  /**
   * The buffers and the ledger of the open ends. Transitions are decided by
   * each particle's own position only, so they are the same on any number
   * of ranks; the ledger sums are exact (exact_sum.h).
   */
  template <int dim>
  class OpenBoundaries
  {
  public:
    /// @p dx the particle spacing; @p eos the fluid's (the buffers' hydrostatic density).
    OpenBoundaries(const SphParameters &parameters, const TaitEOS &eos, double dx);

    /// Fluid particles with x > @p outflow_x leave (open channel end).
    void   set_outflow_x(const double x) { outflow_x_ = x; }
    double outflow_x() const { return outflow_x_; }
    /// At most one inlet (side upstream) and one outlet (side downstream).
    void set_boundaries(std::vector<OpenBoundary> b) { boundaries_ = std::move(b); }
    const std::vector<OpenBoundary> &boundaries() const { return boundaries_; }
    /// The state (h_b, U_b) of boundary @p k (OpenBoundary::set_state()), and
    /// whether its sampled section is dry (an outlet then keeps the velocities).
    void set_state(std::size_t k, const SectionState &s, double dx, double U_particles,
                   bool dry_fluid);
    /// Neither a buffer nor an outflow end (periodic x needs that).
    bool closed() const
    {
      return boundaries_.empty() && !(outflow_x_ < std::numeric_limits<double>::infinity());
    }

    /// The fastest buffer particle's speed under the current states.
    double max_buffer_speed() const;
    /// The fluid pass's bound on the buffer particles' speed (twice the
    /// fastest), remembered for speed_rose().
    double bound_buffer_speed();
    /// Has the buffer speed risen above what the last bound assumed?
    bool speed_rose() const;
    /// Was a buffer particle born near the plane since the last call (then
    /// the pair lists must be rebuilt)? Resets the flag, and remembers a
    /// yes for take_absorb_due().
    bool take_births_near_plane();
    /// Did take_births_near_plane() say yes on this rank since the last
    /// call (then the rebuild it forced must absorb overlapped fluid)?
    /// Resets the flag.
    bool take_absorb_due()
    {
      const bool due = absorb_due_;
      absorb_due_    = false;
      return due;
    }

    /// After the drift of the fluid by @p dt: the buffer particles' motion,
    /// the transitions and the births (open_boundaries.cc).
    void pass(ParticleSet<dim> &P, std::size_t owned, double dt);
    /// After a rebuild, in reverse flow at the inlet or after buffer
    /// particles were reborn at its near end on any rank (@p reborn_near,
    /// the same on every rank): fluid within 0.6 dx of an inlet particle
    /// joins the buffer (gone, inflow -= m), so that no two particles overlap.
    void absorb_overlapped_fluid(ParticleSet<dim> &P, std::size_t owned,
                                 const NeighbourList<dim> &list, bool reborn_near);
    /// At a rebuild: the births since the last one join @p P. Are there any?
    bool take_pending(ParticleSet<dim> &P);
    /// The mass of fluid that left beyond outflow_x (drift).
    void add_outflow(const ExactSum &m) { outflow += m; }

    /// kg (2D: kg/m) that entered through the inlet, net, all ranks. Collective.
    double inflow_mass(MPI_Comm comm) const { return inflow.global(comm).value(); }
    /// kg (2D: kg/m) that left (outflow_x and outlet), all ranks. Collective.
    double outflow_mass(MPI_Comm comm) const { return outflow.global(comm).value(); }
    /// Particles created since the start, all ranks. Collective.
    unsigned long long births(MPI_Comm comm) const;

    /// The checkpoint's view (checkpoint.h): this rank's ledger, births and flag.
    const ExactSum         &outflow_share() const { return outflow; }
    const ExactSum         &inflow_share() const { return inflow; }
    const ParticleSet<dim> &pending_births() const { return pending; }
    int                     births_near_plane() const { return births_near_plane_; }
    /// A restart, before the first rebuild: the ledger shares and the births count.
    void restore_ledger(const ExactSum &out, const ExactSum &in, unsigned long long n_births);
    /// A restart, after it: the pending births @p born and the flag @p near (kept on @p root only).
    void restore_pending(ParticleSet<dim> born, int near, bool root);

  private:
    /// Set the state of buffer particle @p i of boundary @p b (velocity, density).
    void set_buffer_state(ParticleSet<dim> &Q, std::size_t i, const OpenBoundary &b) const;

    SphParameters             prm;
    TaitEOS                   eos_;
    double                    dx;
    double                    outflow_x_ = std::numeric_limits<double>::infinity();
    std::vector<OpenBoundary> boundaries_;
    ExactSum                  outflow; ///< this rank's share of the outflow
    ExactSum                  inflow;  ///< this rank's share of the net inflow
    /// Buffer particles born on this rank since the last rebuild: inert
    /// (out of every fluid particle's reach) until the rebuild adds them.
    ParticleSet<dim>   pending;
    unsigned long long n_births           = 0; ///< this rank's
    int                births_near_plane_ = 0; ///< rebuild at the next evaluation
    bool               absorb_due_        = false; ///< that rebuild absorbs overlapped fluid
    double             buffer_speed_assumed = 0; ///< by the last displacement bound
  };

  extern template class OpenBoundaries<2>;
  extern template class OpenBoundaries<3>;
} // namespace tsunamix::sph
