#pragma once
/**
 * @file size_estimate.h
 * How many particles an SPH run will hold and what memory they take,
 * estimated from the parameters before anything is allocated (user guide,
 * "Size of a run"), so that the driver can refuse a run the machine
 * cannot hold. The estimate follows the particle layout of
 * sph/dam_break_geometry.cc.
 */
#include "common/run_parameters.h"

namespace tsunamix::sph
{
  /// The SPH's share of a run's size.
  struct SizeEstimate
  {
    double particles      = 0; ///< at most, over the run (fluid, walls, inflow)
    double bytes_per_node = 0; ///< with @p ranks_on_node ranks on this node
  };

  /// The estimate for the SPH's own parameters @p prm (in coupled mode: the
  /// SPH's part of the domain) with @p ranks_on_node ranks sharing this node.
  SizeEstimate estimate_size(const RunParameters &prm, int ranks_on_node);
} // namespace tsunamix::sph
