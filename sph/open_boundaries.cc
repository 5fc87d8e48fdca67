/**
 * @file open_boundaries.cc
 * OpenBoundaries: the state and the motion of the buffer particles, the
 * fluid <-> buffer transitions and the births (docs/theory.md, "Open
 * boundaries"; the characteristic states are in open_boundary.cc).
 */
#include "sph/open_boundaries.h"

#include <algorithm>
#include <cmath>

#include "sph/gravity.h"

namespace tsunamix::sph
{
  template <int dim>
  OpenBoundaries<dim>::OpenBoundaries(const SphParameters &parameters, const TaitEOS &eos,
                                      const double spacing)
    : prm(parameters)
    , eos_(eos)
    , dx(spacing)
  {}

  template <int dim>
  void OpenBoundaries<dim>::set_state(const std::size_t k, const SectionState &s,
                                      const double spacing, const double U_particles,
                                      const bool dry_fluid)
  {
    boundaries_[k].dry_fluid = dry_fluid;
    boundaries_[k].set_state(s, spacing, U_particles);
  }

  template <int dim>
  double OpenBoundaries<dim>::bound_buffer_speed()
  {
    // buffer particles move at the speed the boundary state gives them (the
    // same on every rank); step() checks collectively if it rose above this
    buffer_speed_assumed = 2.0 * max_buffer_speed();
    return buffer_speed_assumed;
  }

  template <int dim>
  bool OpenBoundaries<dim>::speed_rose() const
  {
    return max_buffer_speed() > buffer_speed_assumed;
  }

  template <int dim>
  bool OpenBoundaries<dim>::take_births_near_plane()
  {
    const bool near    = births_near_plane_;
    births_near_plane_ = 0;
    absorb_due_        = absorb_due_ || near;
    return near;
  }

  template <int dim>
  bool OpenBoundaries<dim>::take_pending(ParticleSet<dim> &P)
  {
    if (pending.size() == 0)
      return false;
    P.append(pending);
    pending.resize(0);
    return true;
  }

  template <int dim>
  void OpenBoundaries<dim>::restore_ledger(const ExactSum &out, const ExactSum &in,
                                           const unsigned long long n_born)
  {
    outflow  = out;
    inflow   = in;
    n_births = n_born;
  }

  template <int dim>
  void OpenBoundaries<dim>::restore_pending(ParticleSet<dim> born, const int near, const bool root)
  {
    // the births wait on the root for the next rebuild, which sends them to their owners
    if (root)
      pending = std::move(born);
    births_near_plane_ = root ? near : 0;
  }

  template <int dim>
  double OpenBoundaries<dim>::max_buffer_speed() const
  {
    // the profiles grow with z: the fastest buffer particle is the top one
    double s = 0;
    for (const auto &b : boundaries_)
      s = std::max({s, std::abs(b.state.U), std::abs(b.u_at(std::max(b.state.h, 0.0)))});
    return s;
  }

  template <int dim>
  void OpenBoundaries<dim>::set_buffer_state(ParticleSet<dim> &Q, const std::size_t i,
                                             const OpenBoundary &b) const
  {
    const int    vert = dim - 1;
    const double z    = Q.x[vert][i] - b.bed; // above the buffer's floor
    const double h    = b.state.h;
    if (b.side == OpenBoundary::upstream)
      {
        // the slots below the buffer's free surface act, those above sleep
        const bool active = z < h;
        Q.kind[i]         = active ? inlet : dormant;
        Q.rho[i] =
          active ? eos_.hydrostatic_density(h - z, gravity_components(prm).normal) : eos_.rho0;
        Q.v[0][i]         = b.u_at(z);
        for (int d = 1; d < dim; ++d)
          Q.v[d][i] = 0.0;
      }
    else
      {
        Q.rho[i] =
          eos_.hydrostatic_density(std::max(h - z, 0.0), gravity_components(prm).normal);
        // a dry section gives no state: the particle keeps its velocity
        if (!b.dry_fluid)
          {
            Q.v[0][i] = b.u_at(z);
            for (int d = 1; d < dim; ++d)
              Q.v[d][i] = 0.0;
          }
      }
    for (int d = 0; d < dim; ++d)
      {
        Q.v_half[d][i] = Q.v[d][i];
        Q.a[d][i]      = 0.0;
      }
    Q.rho_half[i] = Q.rho[i];
    Q.drho[i]     = 0.0;
  }

  // Open boundaries (open_boundary.h, docs/theory.md "Open boundaries"),
  // after the drift of the fluid: every owned buffer particle takes its
  // boundary's state and moves with it; then the transitions, decided by
  // each particle's own position only (so they are the same on any number of
  // ranks):
  //   inlet  -> fluid   crossed the plane into the fluid (inflow += m); a new
  //                     inlet particle is born `depth` behind it (next generation id)
  //   dormant at the plane, or any inlet particle out of the far end (reverse
  //                     flow): reborn at the other end of the buffer, same id
  //   fluid  -> gone    flowed back into the inlet buffer by more than dx/2 while the
  //                     buffer flows out (inflow -= m); while it flows in or rests,
  //                     such a stray particle is reflected at plane - dx/2
  //   fluid  -> outlet  crossed the outlet plane (outflow += m)
  //   outlet -> fluid   flowed back (outflow -= m)
  //   outlet -> gone    out of the far end of the outlet buffer
  // Births wait in `pending` until the next rebuild: a particle born at the
  // far end is out of every fluid particle's reach (the buffer is deeper than
  // 2 l + skin); one born at the near end (reverse flow) forces a rebuild at
  // the next evaluation.
  template <int dim>
  void OpenBoundaries<dim>::pass(ParticleSet<dim> &P, const std::size_t owned, const double dt)
  {
    if (boundaries_.empty())
      return;
    const OpenBoundary *in = nullptr, *out = nullptr;
    for (const auto &b : boundaries_)
      (b.side == OpenBoundary::upstream ? in : out) = &b;
    const std::size_t n    = owned;
    ExactSum          d_in, d_out;
    ParticleSet<dim>  born;
    int               near = 0;
    auto              advance_buffer = [&](ParticleSet<dim> &Q, const std::size_t i) {
      const OpenBoundary &b = Q.kind[i] == outlet ? *out : *in;
      set_buffer_state(Q, i, b);
      for (int d = 0; d < dim; ++d)
        Q.x[d][i] += dt * Q.v[d][i];
      return &b;
    };
    auto rebirth = [&](const std::size_t i, const double shift, const std::uint64_t id) {
      const std::size_t k = born.size();
      Vec<dim>          x;
      for (int d = 0; d < dim; ++d)
        x[d] = P.x[d][i];
      x[0] += shift;
      born.add(x, P.rho[i], P.mass[i], static_cast<ParticleKind>(P.kind[i]));
      born.id[k] = id;
      set_buffer_state(born, k, *in);
    };
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::uint8_t k = P.kind[i];
        if (k == wall || k == gone)
          continue;
        if (k == fluid)
          {
            const double x = P.x[0][i];
            // half a spacing of tolerance: the fluid at the plane jitters,
            // and the buffer's pressure pushes a particle that strayed in back
            if (in && x < in->plane - 0.5 * dx)
              {
                if (in->U_buffer < -0.01 * std::sqrt(prm.gravity * std::max(in->state.h, 0.0)))
                  {
                    P.kind[i] = gone; // reverse flow: the inlet buffer carries this water now
                    d_in.add(-P.mass[i]);
                  }
                else
                  {
                    // the buffer flows into the domain (or rests): a stray
                    // particle is reflected at the tolerance plane, as by a wall
                    P.x[0][i] = 2.0 * (in->plane - 0.5 * dx) - x;
                    P.v[0][i] = std::abs(P.v[0][i]);
                    P.v_half[0][i] = std::abs(P.v_half[0][i]);
                  }
              }
            else if (out && out->in_buffer(x))
              {
                P.kind[i] = outlet;
                d_out.add(P.mass[i]);
                set_buffer_state(P, i, *out);
              }
            continue;
          }
        if ((k == outlet && !out) || (k != outlet && !in))
          continue;
        const OpenBoundary &b = *advance_buffer(P, i);
        const double        x = P.x[0][i];
        if (b.side == OpenBoundary::downstream)
          {
            if (b.beyond(x))
              P.kind[i] = gone; // left; counted when it entered the buffer
            else if (!b.in_buffer(x))
              {
                P.kind[i] = fluid; // reverse flow at the outlet
                d_out.add(-P.mass[i]);
              }
            continue;
          }
        if (!b.in_buffer(x))
          {
            if (P.kind[i] == inlet)
              {
                // into the fluid; the slot's next generation fills the far end
                P.kind[i] = fluid;
                d_in.add(P.mass[i]);
                rebirth(i, -b.depth, P.id[i] + b.n_slots * static_cast<std::uint64_t>(b.layers));
                // the newborn's mass: its own hydrostatic density times the cell volume
                born.mass.back() = born.rho.back() * std::pow(dx, dim);
              }
            else
              {
                rebirth(i, -b.depth, P.id[i]); // a dormant slot goes round
                P.kind[i] = gone;
              }
          }
        else if (b.beyond(x))
          {
            rebirth(i, b.depth, P.id[i]); // reverse flow: round to the near end
            P.kind[i] = gone;
            near      = 1;
          }
      }
    // the pending births move with the buffer too (they cannot reach the
    // plane before the next rebuild)
    for (std::size_t i = 0; i < pending.size(); ++i)
      advance_buffer(pending, i);
    pending.append(born);
    n_births += born.size();
    births_near_plane_ |= near;
    inflow += d_in;
    outflow += d_out;
  }

  template <int dim>
  void OpenBoundaries<dim>::absorb_overlapped_fluid(ParticleSet<dim> &P, const std::size_t owned,
                                                     const NeighbourList<dim> &list,
                                                     const bool reborn_near)
  {
    // In reverse flow the buffer moves upstream and its particles that pass
    // the far end are reborn at the near end, where fluid that followed the
    // buffer may sit within the half-spacing tolerance: such a pair would
    // overlap, and the pressure spike throws the fluid particle through the
    // floor. The fluid particle joins the buffer instead (the owner decides
    // from positions alone, so any rank count decides the same). Rebirths
    // at the near end also come with a slow backward buffer, below the
    // reverse-flow threshold of pass() (where stray fluid is still
    // reflected, not taken back): the backwash of a wave turns there (a
    // coupled coastal run threw particles through the inlet's floor at
    // U_b = -0.9 % of sqrt(g h_b) before @p reborn_near covered it).
    const OpenBoundary *in = nullptr;
    for (const auto &b : boundaries_)
      if (b.side == OpenBoundary::upstream)
        in = &b;
    if (!in ||
        !(reborn_near || in->U_buffer < -0.01 * std::sqrt(prm.gravity * std::max(in->state.h, 0.0))))
      return;
    const double r2_min = 0.36 * dx * dx;
    ExactSum     removed;
    for (std::size_t i = 0; i < owned; ++i)
      {
        if (P.kind[i] != fluid || P.x[0][i] > in->plane + 1.5 * dx)
          continue;
        for (std::uint64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
          {
            const std::uint32_t j = list.neighbours[k];
            if (P.kind[j] != inlet)
              continue;
            double r2 = 0;
            for (int d = 0; d < dim; ++d)
              r2 += (P.x[d][i] - P.x[d][j]) * (P.x[d][i] - P.x[d][j]);
            if (r2 < r2_min)
              {
                P.kind[i] = gone;
                removed.add(-P.mass[i]);
                break;
              }
          }
      }
    inflow += removed;
  }

  template <int dim>
  unsigned long long OpenBoundaries<dim>::births(MPI_Comm comm) const
  {
    unsigned long long n = n_births;
    MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
    return n;
  }

  template class OpenBoundaries<2>;
  template class OpenBoundaries<3>;
} // namespace tsunamix::sph
