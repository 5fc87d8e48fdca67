#include "sph/bathymetry_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/errors.h"
#include "sph/gravity.h"

namespace tsunamix::sph
{
  template <int dim>
  DamBreakGeometry<dim> make_bathymetry_geometry(const CoastalSea &sea, const SphParameters &sph,
                                                 const TaitEOS &eos, const OpenEnds &ends)
  {
    DamBreakGeometry<dim> G;
    const double          dx = sph.particle_spacing;
    const double          l  = sph.smoothing_length_ratio * dx;
    const int nl = sph.wall_layers > 0 ? sph.wall_layers : static_cast<int>(std::ceil(2.0 * l / dx));
    G.wall_layers = nl;
    const long nX = static_cast<long>(std::floor((sea.x1 - sea.x0) / dx + 1e-9));
    const long nY = dim == 3 ? static_cast<long>(std::floor((sea.y1 - sea.y0) / dx + 1e-9)) : 1;
    if (nX < 2 || nY < 1)
      throw InputError("Bathymetry/File: its extent holds fewer than two columns of SPH/Particle "
                       "spacing = " + std::to_string(dx) + " m");
    const double g  = gravity_components(sph).normal;
    const double Vp = std::pow(dx, dim);

    // the bed of every interior column, and the column's plan position
    auto xc = [&](const long i) { return sea.x0 + (i + 0.5) * dx; };
    auto yc = [&](const long j) { return dim == 3 ? sea.y0 + (j + 0.5) * dx : 0.0; };
    std::vector<double> zb(static_cast<std::size_t>(nX * nY));
    auto bed_at = [&](const long i, const long j) -> double & {
      return zb[static_cast<std::size_t>(std::clamp(j, 0L, nY - 1) * nX + std::clamp(i, 0L, nX - 1))];
    };
    double z_low = std::numeric_limits<double>::infinity();
    for (long j = 0; j < nY; ++j)
      for (long i = 0; i < nX; ++i)
        {
          bed_at(i, j) = sea.bed(xc(i), yc(j));
          z_low        = std::min(z_low, bed_at(i, j));
        }
    const double deepest = std::max(sea.still_water_level - z_low, dx);
    G.wall_top           = z_low + sph.wall_height_ratio * deepest;

    // the lowest bed within nl columns: the column's wall reaches nl dx below it
    auto lowest_near = [&](const long i, const long j) {
      double lo = std::numeric_limits<double>::infinity();
      for (long jj = (dim == 3 ? j - nl : 0); jj <= (dim == 3 ? j + nl : 0); ++jj)
        for (long ii = i - nl; ii <= i + nl; ++ii)
          lo = std::min(lo, bed_at(ii, jj));
      return lo - nl * dx;
    };
    // an inlet at x0 (coupled mode): nb columns of buffer slots on the bed
    // of column 0 instead of the seaward wall
    const int  nb       = ends.inlet ? buffer_layers(sph) : 0;
    const double z_in   = bed_at(0, 0);
    const long n_levels = ends.inlet ?
                            std::max(static_cast<long>(std::ceil((G.wall_top - z_in) / dx - 0.5)),
                                     static_cast<long>(std::ceil(1.5 * ends.max_inlet_depth / dx))) :
                            0;
    OpenBoundary inlet;
    if (ends.inlet)
      {
        if constexpr (dim == 3)
          throw InputError("Geometry = bathymetry: an SPH inlet (coupled mode) on a bed from a "
                           "raster is not implemented yet (2D SPH / 1D SWE only)");
        inlet.side    = OpenBoundary::upstream;
        inlet.plane   = sea.x0;
        inlet.layers  = nb;
        inlet.depth   = nb * dx;
        inlet.bed     = z_in;
        inlet.profile = ends.profile;
        inlet.z0      = ends.z0;
        inlet.set_state({ends.inlet_depth, ends.inlet_velocity}, dx);
      }
    struct Slot
    {
      Vec<dim>      x;
      std::uint64_t slot, generation;
    };
    std::vector<Slot> slots;
    const long j_lo = dim == 3 ? -nl : 0, j_hi = dim == 3 ? nY + nl : 1;
    double     box_z = std::numeric_limits<double>::infinity();
    for (long i = -std::max<long>(nl, nb); i < nX + nl; ++i)
      for (long j = j_lo; j < j_hi; ++j)
        {
          if (ends.inlet && i < -nb)
            continue;
          if (ends.inlet && i < 0)
            {
              // the inlet buffer: its floor, and slot k of generation i + nb
              Vec<dim> x{};
              x[0] = xc(i);
              for (long k = -nl; k < n_levels; ++k)
                {
                  x[dim - 1] = z_in + (k + 0.5) * dx;
                  if (k < 0)
                    G.particles.add(x, eos.rho0, eos.rho0 * Vp, wall);
                  else
                    slots.push_back({x, static_cast<std::uint64_t>(k),
                                     static_cast<std::uint64_t>(i + nb)});
                }
              box_z = std::min(box_z, z_in - nl * dx);
              continue;
            }
          const bool   end_x = (i < 0 && !ends.inlet) || i >= nX;
          const bool   end_y = dim == 3 && (j < 0 || j >= nY);
          const double z0    = bed_at(i, j);
          const double lo    = lowest_near(i, j);
          box_z              = std::min(box_z, lo);
          const long   k_lo  = static_cast<long>(std::ceil((lo - z0) / dx - 0.5));
          Vec<dim>     x{};
          x[0] = xc(i);
          if constexpr (dim == 3)
            x[1] = yc(j);
          // the sea over this column: still level plus the wave, where the bed is below the level
          const long ic = std::clamp(i, 0L, nX - 1);
          // m layers of spacing dz = h / m over the column's depth h
          const double d   = sea.still_water_level - z0;
          const double eta = sea.wave && d > 0 ? sea.wave->elevation(x[0]) : 0.0;
          const long   m   = d > 0 ? std::lround((d + eta) / dx) : 0; // water layers
          const double dz  = m > 0 ? (d + eta) / m : dx;
          const long   k_top =
            end_x || end_y ?
              std::max(0L, static_cast<long>(std::ceil((G.wall_top - z0) / dx - 0.5))) :
              m;
          for (long k = k_lo; k < k_top; ++k)
            {
              x[dim - 1] = z0 + (k + 0.5) * (k < 0 || end_x || end_y ? dx : dz);
              if (k < 0 || end_x || end_y)
                {
                  G.particles.add(x, eos.rho0, eos.rho0 * Vp, wall);
                  auto &n = G.particles.normal;
                  if (k == -1 && !end_x && !end_y)
                    {
                      // the bed's normal, from its slope over one spacing
                      const double sx = (bed_at(ic + 1, j) - bed_at(ic - 1, j)) /
                                        ((std::min(ic + 1, nX - 1) - std::max(ic - 1, 0L)) * dx);
                      double sy = 0;
                      if constexpr (dim == 3)
                        {
                          const long jc = std::clamp(j, 0L, nY - 1);
                          sy = (bed_at(ic, jc + 1) - bed_at(ic, jc - 1)) /
                               ((std::min(jc + 1, nY - 1) - std::max(jc - 1, 0L)) * dx);
                        }
                      const double norm = std::sqrt(1 + sx * sx + sy * sy);
                      n[0].back()       = -sx / norm;
                      if constexpr (dim == 3)
                        n[1].back() = -sy / norm;
                      n[dim - 1].back() = 1.0 / norm;
                    }
                  else if (k >= 0 && end_x != end_y)
                    {
                      // the end and side walls' surface layers (corners get none)
                      if (i == -1)
                        n[0].back() = 1.0;
                      else if (i == nX)
                        n[0].back() = -1.0;
                      else if (dim == 3 && j == -1)
                        n[1 % dim].back() = 1.0;
                      else if (dim == 3 && j == nY)
                        n[1 % dim].back() = -1.0;
                    }
                  continue;
                }
              // water: hydrostatic under the column's surface, a volume of
              // dx^(dim-1) dz, the wave's depth-mean velocity and the vertical
              // velocity that continuity and the bed give it
              // (u z_b' - (z - z_b) du/dx)
              const double rho = eos.hydrostatic_density((m - k - 0.5) * dz, g);
              G.particles.add(x, rho, rho * Vp / dx * dz, fluid);
              if (sea.wave)
                {
                  const double y = dim == 3 ? x[1 % dim] : 0.0;
                  auto u_at = [&](const double s) {
                    const double ds = sea.still_water_level - sea.bed(s, y);
                    return ds > 0 ? sea.wave->velocity(s, ds) : 0.0;
                  };
                  const double u    = u_at(x[0]);
                  const double dudx = (u_at(x[0] + 0.5 * dx) - u_at(x[0] - 0.5 * dx)) / dx;
                  const double sx   = (sea.bed(x[0] + 0.5 * dx, y) - sea.bed(x[0] - 0.5 * dx, y)) / dx;
                  const double w    = u * sx - (k + 0.5) * dz * dudx;
                  G.particles.v[0].back()            = u;
                  G.particles.v_half[0].back()       = u;
                  G.particles.v[dim - 1].back()      = w;
                  G.particles.v_half[dim - 1].back() = w;
                }
            }
        }
    if (ends.inlet)
      {
        // the slots' particles, ids after all others (the inlet numbers its
        // births from there): active below the inflow depth, dormant above
        const double g_in = gravity_components(sph).normal;
        inlet.id_base     = G.particles.size();
        inlet.n_slots     = static_cast<std::uint64_t>(n_levels);
        for (const auto &sl : slots)
          {
            const double z      = sl.x[dim - 1] - inlet.bed;
            const bool   active = z < inlet.state.h;
            const double rho    = active ? eos.hydrostatic_density(inlet.state.h - z, g_in) : eos.rho0;
            G.particles.add(sl.x, rho, rho * Vp, active ? sph::inlet : dormant);
            G.particles.id.back()     = inlet.id_base + sl.slot + inlet.n_slots * sl.generation;
            G.particles.v[0].back()      = inlet.u_at(z);
            G.particles.v_half[0].back() = inlet.u_at(z);
          }
        G.boundaries.push_back(inlet);
      }
    const double thick = nl * dx;
    G.box_low.fill(-std::numeric_limits<double>::infinity());
    G.box_high.fill(std::numeric_limits<double>::infinity());
    G.box_low[0]       = ends.inlet ? sea.x0 - nb * dx - dx : sea.x0 - thick - dx;
    G.box_high[0]      = sea.x0 + nX * dx + thick + dx;
    G.box_low[dim - 1] = box_z - dx;
    if constexpr (dim == 3)
      {
        G.box_low[1]  = sea.y0 - thick - dx;
        G.box_high[1] = sea.y0 + nY * dx + thick + dx;
      }
    G.outflow_x = std::numeric_limits<double>::infinity();
    return G;
  }

  template DamBreakGeometry<2> make_bathymetry_geometry<2>(const CoastalSea &,
                                                           const SphParameters &, const TaitEOS &,
                                                           const OpenEnds &);
  template DamBreakGeometry<3> make_bathymetry_geometry<3>(const CoastalSea &,
                                                           const SphParameters &, const TaitEOS &,
                                                           const OpenEnds &);
} // namespace tsunamix::sph
