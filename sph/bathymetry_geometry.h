#pragma once
/**
 * @file bathymetry_geometry.h
 * Initial particles of a coastal SPH run (Geometry = bathymetry,
 * ../shared/CONTRACT.md §5, docs/theory.md "Bathymetry"): the bed of
 * Bathymetry/File (2D: the CSV profile z(x); 3D: the raster z(x, y)) as
 * wall particles, the sea below Waves/Still water level as fluid, with the
 * solitary wave of Waves/Type = solitary riding on it.
 *
 * The lattice follows the bed column by column: column (i, j) stands at
 * x_i = x0 + (i + 1/2) dx (3D: y_j likewise) with its bed's wall particles
 * at z = z_b(x_i, y_j) + (k + 1/2) dx, k < 0, and its water, of depth h to
 * the still level plus the wave, in m = round(h / dx) layers of spacing
 * dz = h / m at z_b + (k + 1/2) dz, 0 <= k < m, each of volume
 * dx^(dim-1) dz: the surface is the wave's, not rounded to a layer. A column holds as many bed layers as reach
 * nl dx below the lowest bed within nl columns, so a steep bed leaves no
 * hole in the wall the kernel sees. The bed's surface layer (k = -1) has
 * the bed's unit normal. The domain's ends (x0, x1 and in 3D the sides)
 * are walls nl columns thick up to the wall top (the lowest bed plus
 * SPH/Wall height ratio times the deepest still depth), standing on the
 * bed of the column next to them. Nothing here reads a file.
 */
#include <functional>
#include <optional>

#include "common/coastal.h"
#include "sph/dam_break_geometry.h"
#include "sph/eos.h"

namespace tsunamix::sph
{
  /// What the coastal geometry needs of a run, already read.
  struct CoastalSea
  {
    /// z_b(x, y), m, z up (2D: y ignored)
    std::function<double(double, double)> bed;
    double x0 = 0, x1 = 0; ///< the SPH's extent along x, m
    double y0 = 0, y1 = 0; ///< 3D: its extent along y, m
    double still_water_level = 0; ///< m
    std::optional<coastal::SolitaryWave> wave; ///< the initial solitary wave, if any
  };

  /// The particles, the domain box and the walls of @p sea (no structures
  /// yet). With @p ends.inlet (coupled mode, 2D only) the seaward end x0 is
  /// an inlet (open_boundary.h) on the bed of the first column instead of a
  /// wall: its buffer's slots from that bed up to the wall top or 1.5 x the
  /// largest inflow depth, its state @p ends' depth and velocity. Throws
  /// InputError where the extent holds fewer than two columns.
  template <int dim>
  DamBreakGeometry<dim> make_bathymetry_geometry(const CoastalSea &sea, const SphParameters &sph,
                                                 const TaitEOS &eos, const OpenEnds &ends = {});
} // namespace tsunamix::sph
