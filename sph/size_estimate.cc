// The estimate is bookkeeping, not hot code; it was computed in app/ (no
// -march=native, so no fused multiply-adds) and the refusal threshold and
// the log's "estimate:" line must not move by a rounding: keep each
// product rounded as there.
#pragma GCC optimize("fp-contract=off")

#include "sph/size_estimate.h"

#include <algorithm>
#include <cmath>

namespace tsunamix::sph
{
  SizeEstimate estimate_size(const RunParameters &prm, const int on_node)
  {
    SizeEstimate e;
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
    // state ~200 B per particle on every rank at set-up (each builds the
    // whole geometry), pair lists ~60 (2D) / ~400 (3D) neighbours of 4 B
    const double lists = prm.dimension == 3 ? 1700.0 : 300.0;
    e.bytes_per_node = e.particles * (200.0 * on_node + lists + 200.0);
    return e;
  }
} // namespace tsunamix::sph
