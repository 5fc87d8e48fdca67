// Subsection SWE: each entry is one Binder call (app/parameter_binding.h);
// its check also gives the SWE its upstream boundary from Dam break/
// Reservoir end = inflow and subsection Inflow, one Inflow for both solvers.
#include <sstream>

#include "app/parameter_binding.h"
#include "sph/open_boundary.h"

namespace tsunamix::parameters
{
  namespace
  {
    /// SWE/Left boundary from subsection Inflow (coupled mode: the SWE holds
    /// the upstream end).
    void inflow_to_swe_boundary(RunParameters &p, const std::string &where)
    {
      check(p.swe.left_boundary == "wall", where, "SWE/Left boundary",
            "= " + p.swe.left_boundary + " conflicts with Dam break/Reservoir end = inflow "
            "(leave it at wall: the Inflow section sets the boundary)");
      const int    swe_dim = p.mode == Mode::coupled ? p.dimension - 1 : p.dimension;
      const double width   = swe_dim == 2 ? p.dam_break.channel_width : 1.0;
      if (p.inflow.type == "discharge")
        {
          p.swe.left_boundary = "inflow";
          std::ostringstream h;
          h.precision(17);
          if (p.inflow.hydrograph_file.empty())
            h << "0:" << p.inflow.discharge * width;
          else
            {
              sph::InflowData data;
              data.type = sph::InflowData::discharge;
              data.read_hydrograph(p.inflow.hydrograph_file);
              for (std::size_t k = 0; k < data.t.size(); ++k)
                h << (k ? ", " : "") << data.t[k] << ":" << data.q[k] * width;
            }
          p.swe.inflow_hydrograph = h.str();
        }
      else
        {
          check(p.inflow.hydrograph_file.empty(), where, "Inflow/Hydrograph file",
                "with Type = state is not supported by the SWE solver yet (its state "
                "boundary is constant): use Type = discharge with a discharge column");
          p.swe.left_boundary  = "state";
          p.swe.state_depth    = p.inflow.depth;
          p.swe.state_velocity = p.inflow.velocity;
        }
    }
  } // namespace

  void bind_swe(Binder &b, RunParameters &p)
  {
    auto &swe = p.swe;
    b.enter("SWE");
    b(swe.cell_size, "Cell size", "0.05", Double(0), "m.");
    b(swe.darcy_friction_factor, "Darcy friction factor", "0", Double(0, 1),
      "f in S_f = f u|u| / (8 g h); 0 = frictionless (flume: about 0.02).");
    b(swe.cfl_number, "CFL number", "0.9", Double(0, 1),
      "tau = CFL * tau_max, tau_max the invariant-domain bound of one Euler step "
      "(positivity holds for CFL <= 1).");
    b(swe.dry_depth, "Dry depth", "1e-6", Double(0), "m: wet/dry cutoff.");
    b(swe.polynomial_degree, "Polynomial degree", "1", Integer(1, 2), "");
    b(swe.second_order, "Second order", "true", Bool(), "Convex-limited high-order update.");
    b(swe.left_boundary, "Left boundary", "wall", Anything(), "wall | outflow | inflow | state");
    b(swe.right_boundary, "Right boundary", "auto", Anything(),
      "auto (from Dam break/Channel end) | wall | outflow | inflow | state");
    b(swe.inflow_hydrograph, "Inflow hydrograph", "", Anything(),
      "t0:Q0, t1:Q1, ... discharge, m^3/s (per unit width in 1D).");
    b(swe.mesh_file, "Mesh file", "", Anything(), "Gmsh mesh for 2D; empty = channel of width W.");
    b(swe.bathymetry, "Bathymetry", "flat", Anything(), "flat | bump");
    b(swe.bump_height, "Bump height", "0.1", Double(0),
      "m: Bathymetry = bump is z = H max(0, 1 - ((x - xc)/w)^2).");
    b(swe.bump_center, "Bump center", "-1", Double(), "m: xc of the bump.");
    b(swe.bump_half_width, "Bump half width", "1", Double(0), "m: w of the bump.");
    b(swe.initial_state, "Initial state", "dam break", Selection("dam break|lake at rest"),
      "dam break: level d0 for x < 0, h0 for x > 0; lake at rest: level d0 "
      "everywhere (well-balancing check).");
    b(swe.state_depth, "State depth", "0", Double(0),
      "m: depth imposed on boundaries of type state (until a coupling sets it).");
    b(swe.state_velocity, "State velocity", "0", Double(), "m/s: x-velocity imposed there.");
    b(swe.smoothness_power, "Smoothness power", "1", Double(0),
      "p of the high-order viscosity indicator alpha^p (docs/swe.md).");
    b.leave();
  }

  void check_swe(RunParameters &p, const std::string &where)
  {
    if (p.mode != Mode::sph && p.dam_break.reservoir_end == ReservoirEnd::inflow)
      inflow_to_swe_boundary(p, where);
    if (p.mode == Mode::swe)
      check(p.swe.cell_size > 0, where, "SWE/Cell size", "must be > 0 m");
  }
} // namespace tsunamix::parameters
