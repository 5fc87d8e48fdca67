#pragma once
/**
 * @file dam_break_geometry.h
 * Initial particles of the dam-break case on a regular lattice of spacing dx:
 * reservoir -L <= x <= 0 of depth d0 (3D: 0 <= y <= W), optional still water
 * h0 over the channel, hydrostatic density, wall particles (floor, reservoir
 * back wall, closed channel end, 3D side walls) in layers thick enough to
 * cover the kernel support. The gate is absent: it vanishes at t = 0.
 * Coordinates: x along the channel, the last coordinate vertical (bed z = 0).
 */
#include <vector>

#include "common/run_parameters.h"
#include "sph/eos.h"
#include "sph/open_boundary.h"
#include "sph/particles.h"
#include "sph/structures.h"
#include "sph/vec.h"

namespace tsunamix::sph
{
  template <int dim>
  struct DamBreakGeometry
  {
    ParticleSet<dim> particles;
    int              wall_layers = 0;
    Vec<dim>         box_low{}, box_high{}; ///< fluid leaving this box is "escaping"
    double           outflow_x = 0;         ///< +inf for a closed end
    double           wall_top  = 0;         ///< m
    std::vector<OpenBoundary> boundaries;   ///< inlet (x = -L) and/or outlet (x = Lc)
    bool             periodic = false;      ///< periodic in x with period [period_x0, period_x1)
    double           period_x0 = 0, period_x1 = 0; ///< m
  };

  /// Open-boundary options of the geometry (from Dam break/Reservoir end,
  /// Channel end, Inflow, Outflow).
  struct OpenEnds
  {
    bool            inlet = false, outlet = false;
    double          inlet_depth   = 0; ///< initial buffer depth, m
    double          inlet_velocity = 0; ///< initial depth-mean velocity, m/s
    double          max_inlet_depth = 0; ///< the inlet buffer's slots reach 1.5 x this
    VelocityProfile profile = VelocityProfile::uniform;
    double          z0      = 1e-5; ///< log-law roughness length, m
    /// from the run parameters (the prescribed inflow at t = 0)
    static OpenEnds from(const RunParameters &p);
  };

  /// Buffer depth in particle spacings: SPH/Buffer layers, or the smallest
  /// that covers the kernel support plus the pair-list skin.
  int buffer_layers(const SphParameters &sph);

  /// With @p structures: their wall sites become wall particles (body =
  /// structure index, normal from the site), and no fluid fills a site
  /// inside a structure (structures.h).
  template <int dim>
  DamBreakGeometry<dim> make_dam_break_geometry(const DamBreakParameters &db,
                                                const SphParameters &sph, const TaitEOS &eos,
                                                const OpenEnds &ends = {},
                                                const StructureSites &structures = {});

  /// A closed rectangular tank of length @p length with water of depth @p depth
  /// (used by the hydrostatic test and Martin & Moyce-like columns).
  template <int dim>
  DamBreakGeometry<dim> make_tank_geometry(double length, double width, double depth,
                                           double water_length, const SphParameters &sph,
                                           const TaitEOS &eos,
                                           const StructureSites &structures = {});

  /// The periodic uniform open channel (Periodic channel subsection): water
  /// of depth h over a floor of length L (columns 0 <= x < L, periodic in x,
  /// no end walls), 3D side walls at y = 0 and y = @p width up to twice the
  /// depth, hydrostatic density under the bed-normal gravity g cos(theta),
  /// uniform initial velocity along x. L and h are rounded to whole spacings.
  template <int dim>
  DamBreakGeometry<dim> make_periodic_channel_geometry(const PeriodicChannelParameters &channel,
                                                       double width, const SphParameters &sph,
                                                       const TaitEOS &eos);
} // namespace tsunamix::sph
