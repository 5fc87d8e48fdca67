/**
 * @file sph_open_boundaries.cc
 * SphSystem, the open boundaries: the state and the motion of the buffer
 * particles and the fluid <-> buffer transitions (docs/theory.md, "Open
 * boundaries"; the characteristic states are in open_boundary.cc).
 */
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "common/errors.h"
#include "sph/gravity.h"
#include "sph/sph_system.h"
#include "sph/stage_timer.h"

namespace tsunamix::sph
{
  template <int dim>
  double SphSystem<dim>::max_buffer_speed() const
  {
    // the profiles grow with z: the fastest buffer particle is the top one
    double s = 0;
    for (const auto &b : boundaries)
      s = std::max({s, std::abs(b.state.U), std::abs(b.u_at(std::max(b.state.h, 0.0)))});
    return s;
  }

  template <int dim>
  void SphSystem<dim>::set_buffer_state(ParticleSet<dim> &Q, const std::size_t i,
                                        const OpenBoundary &b) const
  {
    const int    vert = dim - 1;
    const double z    = Q.x[vert][i];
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
  void SphSystem<dim>::open_boundary_pass(const double dt)
  {
    if (boundaries.empty())
      return;
    const OpenBoundary *in = nullptr, *out = nullptr;
    for (const auto &b : boundaries)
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
    births_near_plane |= near;
    inflow += d_in;
    outflow += d_out;
  }

  template <int dim>
  void SphSystem<dim>::absorb_overlapped_fluid()
  {
    // In reverse flow the buffer moves upstream and its particles that pass
    // the far end are reborn at the near end, where fluid that followed the
    // buffer may sit within the half-spacing tolerance: such a pair would
    // overlap, and the pressure spike throws the fluid particle through the
    // floor. The fluid particle joins the buffer instead (the owner decides
    // from positions alone, so any rank count decides the same).
    const OpenBoundary *in = nullptr;
    for (const auto &b : boundaries)
      if (b.side == OpenBoundary::upstream)
        in = &b;
    if (!in || !(in->U_buffer < -0.01 * std::sqrt(prm.gravity * std::max(in->state.h, 0.0))))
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
  unsigned long long SphSystem<dim>::births() const
  {
    unsigned long long n = n_births;
    MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
    return n;
  }
  template double SphSystem<2>::max_buffer_speed() const;
  template double SphSystem<3>::max_buffer_speed() const;
  template void SphSystem<2>::set_buffer_state(ParticleSet<2> &, std::size_t, const OpenBoundary &) const;
  template void SphSystem<3>::set_buffer_state(ParticleSet<3> &, std::size_t, const OpenBoundary &) const;
  template void SphSystem<2>::open_boundary_pass(double);
  template void SphSystem<3>::open_boundary_pass(double);
  template unsigned long long SphSystem<2>::births() const;
  template unsigned long long SphSystem<3>::births() const;
  template void SphSystem<2>::absorb_overlapped_fluid();
  template void SphSystem<3>::absorb_overlapped_fluid();
} // namespace tsunamix::sph
