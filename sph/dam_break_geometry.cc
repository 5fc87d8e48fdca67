#include "sph/dam_break_geometry.h"

#include <cmath>
#include <limits>

namespace tsunamix::sph
{
  namespace
  {
    /// Generic lattice filler: cells (i[, j], k) of size dx, centre at
    /// (x0 + (i + 1/2) dx, ...). Solid cells become walls; water cells fluid.
    template <int dim>
    DamBreakGeometry<dim> fill(const double L, const double Lc, const double W, const double d0,
                               const double h0, const bool open_end, const double water_end,
                               const SphParameters &sph, const TaitEOS &eos)
    {
      DamBreakGeometry<dim> G;
      const double          dx = sph.particle_spacing;
      const double          l  = sph.smoothing_length_ratio * dx;
      const int nl = sph.wall_layers > 0 ? sph.wall_layers : static_cast<int>(std::ceil(2.0 * l / dx));
      G.wall_layers = nl;
      const long nL = std::lround(L / dx);  // reservoir columns
      const long nC = std::lround(Lc / dx); // channel columns
      const long nW = dim == 3 ? std::max(1L, std::lround(W / dx)) : 1;
      const long nd = std::lround(d0 / dx);
      const long nh = std::lround(h0 / dx);
      const long nw_water_end = std::lround((water_end + L) / dx); // fluid columns in [0, this)
      G.wall_top = sph.wall_height_ratio * d0;
      const long ntop = static_cast<long>(std::ceil(G.wall_top / dx));
      const double g  = sph.gravity;
      const double Vp = std::pow(dx, dim);

      const long i_end = nL + nC + nl; // exclusive; walls or floor extension past the end
      const long j_lo = dim == 3 ? -nl : 0, j_hi = dim == 3 ? nW + nl : 1;
      for (long i = -nl; i < i_end; ++i)
        for (long j = j_lo; j < j_hi; ++j)
          for (long k = -nl; k < ntop; ++k)
            {
              Vec<dim> x;
              x[0]       = -L + (i + 0.5) * dx;
              x[dim - 1] = (k + 0.5) * dx;
              if constexpr (dim == 3)
                x[1] = (j + 0.5) * dx;
              const bool side  = dim == 3 && (j < 0 || j >= nW);
              const bool back  = i < 0;
              const bool end   = i >= nL + nC;
              const bool floor = k < 0;
              if (floor || back || side || (end && !open_end))
                {
                  // Floor everywhere; vertical walls up to wall_top.
                  if (end && open_end && !floor)
                    continue;
                  G.particles.add(x, eos.rho0, eos.rho0 * Vp, wall);
                  continue;
                }
              if (end)
                continue;
              // Water: reservoir (i < nL) to depth d0, channel to depth h0.
              const bool in_reservoir = i < nL && i < nw_water_end;
              const long depth_cells  = in_reservoir ? nd : (i < nL ? 0 : nh);
              if (k < depth_cells)
                {
                  const double depth = (in_reservoir ? nd : nh) * dx;
                  const double rho   = eos.hydrostatic_density(depth - x[dim - 1], g);
                  G.particles.add(x, rho, rho * Vp, fluid);
                }
            }
      const double thick = nl * dx;
      G.box_low.fill(-std::numeric_limits<double>::infinity());
      G.box_high.fill(std::numeric_limits<double>::infinity());
      G.box_low[0]       = -L - thick;
      G.box_high[0]      = open_end ? std::numeric_limits<double>::infinity() : Lc + thick;
      G.box_low[dim - 1] = -thick;
      if constexpr (dim == 3)
        {
          G.box_low[1]  = -thick;
          G.box_high[1] = W + thick;
        }
      G.outflow_x = open_end ? Lc : std::numeric_limits<double>::infinity();
      return G;
    }
  } // namespace

  template <int dim>
  DamBreakGeometry<dim> make_dam_break_geometry(const DamBreakParameters &db,
                                                const SphParameters &sph, const TaitEOS &eos)
  {
    return fill<dim>(db.reservoir_length, db.channel_length, db.channel_width,
                     db.impoundment_depth, db.still_water_depth, db.open_end, 0.0, sph, eos);
  }

  template <int dim>
  DamBreakGeometry<dim> make_tank_geometry(const double length, const double width,
                                           const double depth, const double water_length,
                                           const SphParameters &sph, const TaitEOS &eos)
  {
    // A tank is a "reservoir" of the water column's length and a closed
    // "channel" for the rest; no still water.
    return fill<dim>(water_length, length - water_length, width, depth, 0.0, false, 0.0, sph,
                     eos);
  }

  template DamBreakGeometry<2> make_dam_break_geometry<2>(const DamBreakParameters &,
                                                          const SphParameters &, const TaitEOS &);
  template DamBreakGeometry<3> make_dam_break_geometry<3>(const DamBreakParameters &,
                                                          const SphParameters &, const TaitEOS &);
  template DamBreakGeometry<2> make_tank_geometry<2>(double, double, double, double,
                                                     const SphParameters &, const TaitEOS &);
  template DamBreakGeometry<3> make_tank_geometry<3>(double, double, double, double,
                                                     const SphParameters &, const TaitEOS &);
} // namespace tsunamix::sph
