#pragma once
/**
 * @file overlap.h
 * The overlap region of the two-way coupling (docs/coupling.md §2): a
 * closed plan-view polygon (x, y), by default the channel strip
 * [x_i, x_i + w] x [0, W]; in 2D-SPH/1D-SWE the SWE nodes and the particles
 * sit on the centre line y = W/2, so one code path serves both dimensions.
 * It decides where the SPH inlet plane (x_i = the polygon's smallest x) and
 * the SWE's interface boundary (x_R = its largest x) are, which SWE nodes
 * and particles lie in the overlap, and how the overlap's water is counted
 * once in the mass ledger. Computed once per run (Overlap::from) and
 * handed to whoever needs it; the polygon is read and checked by the
 * geometry library (geometry/polygon.h, CGAL).
 */
#include <array>
#include <string>
#include <vector>

#include "common/run_parameters.h"

namespace tsunamix::coupling
{
  struct Overlap
  {
    std::vector<std::array<double, 2>> polygon; ///< closed: vertices in order, not repeated
    double x_inlet = 0;  ///< SPH inlet plane x_i, m
    double x_swe   = 0;  ///< SWE interface boundary x_R, m
    double width   = 0;  ///< channel width W, m
    /// the domain's upstream end: -Reservoir length, or with Geometry =
    /// bathymetry the bed's first x (the SWE's seaward boundary), m
    double x_begin = 0;
    double bed_at_inlet = 0; ///< Geometry = bathymetry: z of the bed at x_i, m (0 otherwise)
    std::string source;  ///< "default strip" or the polygon file

    /// From Coupling/Interface position, Overlap width and Overlap polygon
    /// file; throws InputError (exit 2) naming the parameter or the file
    /// and the fault: unreadable, open, self-intersecting, degenerate, not
    /// the channel strip, outside the domain, narrower than the kernel
    /// support plus the inlet buffer, or off the particle lattice.
    static Overlap from(const RunParameters &prm);

    /// Share of the lumped control volume [x - dx/2, x + dx/2] of an SWE
    /// node at @p x (cell size @p dx) that lies upstream of the overlap:
    /// the part of the SWE's water the ledger counts (the overlap's water
    /// is the SPH's).
    double swe_weight(double x, double dx) const;
  };
} // namespace tsunamix::coupling
