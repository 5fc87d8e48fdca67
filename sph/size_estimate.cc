// The estimate is bookkeeping, not hot code; it was computed in app/ (no
// -march=native, so no fused multiply-adds) and the refusal threshold and
// the log's "estimate:" line must not move by a rounding: keep each
// product rounded as there.
#pragma GCC optimize("fp-contract=off")

#include "sph/size_estimate.h"

#include "common/coastal.h"

#include <algorithm>
#include <cmath>

namespace tsunamix::sph
{
  namespace
  {
    double bytes_per_particle(const RunParameters &prm, const int on_node)
    {
      // state ~200 B per particle on every rank at set-up (each builds the
      // whole geometry), pair lists ~60 (2D) / ~400 (3D) neighbours of 4 B
      const double lists = prm.dimension == 3 ? 1700.0 : 300.0;
      return 200.0 * on_node + lists + 200.0;
    }

    /// Geometry = bathymetry (sph/bathymetry_geometry.h): per column of the
    /// bed, the water to the level plus the wave's height and the bed's
    /// layers (and the steps between columns); the end walls to their top.
    SizeEstimate estimate_bathymetry_size(const RunParameters &prm, const int on_node)
    {
      const auto   bed = coastal::Bed::read(prm);
      const auto  &s   = prm.sph;
      const double dx  = s.particle_spacing;
      const double nl  = s.wall_layers > 0 ? s.wall_layers : std::ceil(2 * s.smoothing_length_ratio);
      const double level = prm.waves.still_water_level;
      const double H     = prm.waves.type == WaveType::solitary ? prm.waves.height : 0.0;
      const double x0    = std::max(bed.x_min(), prm.bathymetry.x_begin); // coupled: x_i
      const long   nX    = std::max(1L, std::lround((bed.x_max() - x0) / dx));
      const long   nY    = prm.dimension == 3 ? std::max(1L, std::lround((bed.y_max() - bed.y_min()) / dx)) : 1;
      double       particles = 0, z_low = 1e300;
      for (long j = 0; j < nY; ++j)
        for (long i = 0; i < nX; ++i)
          {
            const double x = x0 + (i + 0.5) * dx, y = bed.y_min() + (j + 0.5) * dx;
            const double z = bed.z(x, y), z_next = bed.z(std::min(x + dx, bed.x_max()), y);
            z_low = std::min(z_low, z);
            particles += std::max(0.0, level + H - z) / dx + nl + 1 + std::abs(z_next - z) / dx;
          }
      const double top = s.wall_height_ratio * std::max(level - z_low, dx) / dx + nl;
      const double ends = prm.dimension == 3 ? 2 * nl * top * (nX + nY + 2 * nl) : 2 * nl * top;
      SizeEstimate e;
      e.particles      = particles + ends;
      e.bytes_per_node = e.particles * bytes_per_particle(prm, on_node);
      return e;
    }
  } // namespace

  SizeEstimate estimate_size(const RunParameters &prm, const int on_node)
  {
    SizeEstimate e;
    if (prm.geometry == Geometry::bathymetry)
      return estimate_bathymetry_size(prm, on_node);
    const auto  &db = prm.dam_break;
    const auto  &s  = prm.sph;
    const double dx = s.particle_spacing;
    const double nl = s.wall_layers > 0 ? s.wall_layers : std::ceil(2 * s.smoothing_length_ratio);
    const auto  &pc  = prm.periodic_channel;
    const double top = pc.enabled ? 2 * pc.depth / dx :
                                    s.wall_height_ratio * db.impoundment_depth / dx;
    const double cols = (pc.enabled ? pc.length :
                                      db.reservoir_length + db.channel_length) / dx +
                        4 * nl + 20;
    const double across = prm.dimension == 3 ? db.channel_width / dx + 2 * nl : 1.0;
    double fluid = pc.enabled ? pc.length * pc.depth / (dx * dx) :
                                (db.reservoir_length * db.impoundment_depth +
                                 db.channel_length * db.still_water_depth) / (dx * dx);
    if (db.reservoir_end == ReservoirEnd::inflow)
      {
        // what the inlet can bring in over the run, and its buffer
        const double q = std::max(std::abs(prm.inflow.discharge),
                                  std::abs(prm.inflow.velocity) * prm.inflow.depth);
        fluid += q * prm.end_time / (dx * dx) + 20 * 1.5 * std::max(top, prm.inflow.depth / dx);
      }
    const double walls = cols * nl + 2 * nl * top + (prm.dimension == 3 ? 2 * nl * cols * top / across : 0.0);
    e.particles = (fluid + walls) * across;
    e.bytes_per_node = e.particles * bytes_per_particle(prm, on_node);
    return e;
  }
} // namespace tsunamix::sph
