#include "sph/dam_break_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/gravity.h"

namespace tsunamix::sph
{
  int buffer_layers(const SphParameters &sph)
  {
    if (sph.buffer_layers > 0)
      return sph.buffer_layers;
    const double support = 2.0 * sph.smoothing_length_ratio; // in dx
    const double skin    = sph.neighbour_skin_ratio * support;
    return static_cast<int>(std::ceil(support + skin - 1e-9));
  }

  OpenEnds OpenEnds::from(const RunParameters &p)
  {
    OpenEnds e;
    e.inlet  = p.dam_break.reservoir_end == ReservoirEnd::inflow;
    e.outlet = p.dam_break.channel_end == ChannelEnd::outflow;
    if (e.inlet)
      {
        InflowData in;
        in.type        = p.inflow.type == "discharge" ? InflowData::discharge : InflowData::state;
        in.depth       = p.inflow.depth;
        in.velocity    = p.inflow.velocity;
        in.discharge_q = p.inflow.discharge;
        if (!p.inflow.hydrograph_file.empty())
          in.read_hydrograph(p.inflow.hydrograph_file);
        e.inlet_depth     = in.depth_at(0.0);
        e.inlet_velocity  = in.type == InflowData::discharge ?
                              in.discharge_at(0.0) / std::max(e.inlet_depth, 1e-12) :
                              in.velocity_at(0.0);
        e.max_inlet_depth = in.depth;
        for (const double h : in.h)
          e.max_inlet_depth = std::max(e.max_inlet_depth, h);
        const auto &vp = p.inflow.velocity_profile;
        e.profile      = vp == "power-1/7" ? VelocityProfile::power_one_seventh :
                         vp == "log-law"   ? VelocityProfile::log_law :
                                             VelocityProfile::uniform;
        // z0 = k_s / 30 (rough); a smooth bed: nu / (9 u_tau) with u_tau ~ 0.05 U
        const double ks = p.sph.equivalent_sand_roughness;
        e.z0            = ks > 0 ? ks / 30.0 :
                                   p.sph.kinematic_viscosity /
                            (9.0 * 0.05 * std::max(std::abs(e.inlet_velocity), 0.01));
      }
    return e;
  }

  namespace
  {
    /// fill's sizes: the lattice in cells, the wall height in cells, gravity
    /// and the particle volume.
    struct LatticeSizes
    {
      bool   open_end;
      double dx;
      int    nl, nb;
      long   nL, nC, nW, nd, nh, nw_water_end, ntop, n_levels;
      double g, Vp;
    };

    /// An inlet buffer site: slot (j, k) of generation (column) i.
    template <int dim>
    struct InletSlot
    {
      Vec<dim>      x;
      std::uint64_t slot, generation;
    };

    /// fill's set-up: the lattice's sizes (sets G's wall layers and wall top).
    template <int dim>
    LatticeSizes lattice_sizes(DamBreakGeometry<dim> &G, const double L, const double Lc,
                               const double W, const double d0, const double h0,
                               const ChannelEnd channel_end, const double water_end,
                               const SphParameters &sph, const OpenEnds &ends)
    {
      const bool            open_end = channel_end == ChannelEnd::open;
      const double          dx = sph.particle_spacing;
      const double          l  = sph.smoothing_length_ratio * dx;
      const int nl = sph.wall_layers > 0 ? sph.wall_layers : static_cast<int>(std::ceil(2.0 * l / dx));
      G.wall_layers = nl;
      const int  nb = buffer_layers(sph);
      const long nL = std::lround(L / dx);  // reservoir columns
      const long nC = std::lround(Lc / dx); // channel columns
      const long nW = dim == 3 ? std::max(1L, std::lround(W / dx)) : 1;
      const long nd = std::lround(d0 / dx);
      const long nh = std::lround(h0 / dx);
      const long nw_water_end = std::lround((water_end + L) / dx); // fluid columns in [0, this)
      G.wall_top = sph.wall_height_ratio * d0;
      const long ntop = static_cast<long>(std::ceil(G.wall_top / dx));
      // inlet slots: levels up to the wall top or 1.5 x the largest inflow depth
      const long n_levels =
        ends.inlet ? std::max(ntop, static_cast<long>(std::ceil(1.5 * ends.max_inlet_depth / dx))) : 0;
      const double g  = gravity_components(sph).normal;
      const double Vp = std::pow(dx, dim);
      return {open_end, dx, nl, nb, nL, nC, nW, nd, nh, nw_water_end, ntop, n_levels, g, Vp};
    }

    /// The lattice pass: walls (with their normals), fluid and outlet-buffer
    /// particles into G, inlet-buffer sites into inlet_slots.
    template <int dim>
    void fill_lattice(DamBreakGeometry<dim> &G, std::vector<InletSlot<dim>> &inlet_slots,
                      const LatticeSizes &sz, const double L, const TaitEOS &eos,
                      const OpenEnds &ends, const StructureSites &structures)
    {
      // lattice sites inside a structure (sorted by index): no fluid there
      std::vector<std::array<long, 3>> solid;
      solid.reserve(structures.sites.size());
      for (const auto &s : structures.sites)
        solid.push_back(s.index);
      std::sort(solid.begin(), solid.end());
      auto in_structure = [&](const long i, const long j, const long k) {
        return !solid.empty() && std::binary_search(solid.begin(), solid.end(),
                                                    std::array<long, 3>{i, j, k});
      };
      const bool   open_end     = sz.open_end;
      const double dx           = sz.dx;
      const int    nl           = sz.nl;
      const int    nb           = sz.nb;
      const long   nL           = sz.nL;
      const long   nC           = sz.nC;
      const long   nW           = sz.nW;
      const long   nd           = sz.nd;
      const long   nh           = sz.nh;
      const long   nw_water_end = sz.nw_water_end;
      const long   ntop         = sz.ntop;
      const long   n_levels     = sz.n_levels;
      const double g            = sz.g;
      const double Vp           = sz.Vp;

      const long i_begin = ends.inlet ? -nb : -nl;
      const long i_end = nL + nC + (ends.outlet ? nb : nl); // exclusive
      const long j_lo = dim == 3 ? -nl : 0, j_hi = dim == 3 ? nW + nl : 1;
      for (long i = i_begin; i < i_end; ++i)
        for (long j = j_lo; j < j_hi; ++j)
          for (long k = -nl; k < std::max(ntop, n_levels); ++k)
            {
              Vec<dim> x;
              x[0]       = -L + (i + 0.5) * dx;
              x[dim - 1] = (k + 0.5) * dx;
              if constexpr (dim == 3)
                x[1] = (j + 0.5) * dx;
              const bool side   = dim == 3 && (j < 0 || j >= nW);
              const bool back   = i < 0;
              const bool end    = i >= nL + nC;
              const bool floor  = k < 0;
              const bool in_buf = (back && ends.inlet) || (end && ends.outlet);
              if (k >= ntop && !(back && ends.inlet))
                continue;
              if (floor || side || (back && !ends.inlet) || (end && !open_end && !ends.outlet))
                {
                  // Floor everywhere (under the buffers too); vertical walls up to wall_top.
                  if (end && open_end && !floor)
                    continue;
                  if (k >= ntop)
                    continue;
                  G.particles.add(x, eos.rho0, eos.rho0 * Vp, wall);
                  // the surface layer's normal (into the fluid); corner particles
                  // of two walls get none (docs/theory.md, Wall model)
                  const bool closed_back = back && !ends.inlet;
                  const bool closed_end  = end && !open_end && !ends.outlet;
                  const bool lateral_in  = !closed_back && !closed_end;
                  auto      &n           = G.particles.normal;
                  if (k == -1 && !side && lateral_in)
                    n[dim - 1].back() = 1.0;
                  else if (k >= 0 && !side && closed_back && i == -1)
                    n[0].back() = 1.0;
                  else if (k >= 0 && !side && closed_end && i == nL + nC)
                    n[0].back() = -1.0;
                  else if (dim == 3 && k >= 0 && lateral_in && !floor && (j == -1 || j == nW))
                    n[1 % dim].back() = j == -1 ? 1.0 : -1.0;
                  continue;
                }
              if (in_buf && back)
                {
                  // inlet slot (j, k), generation i + nb: active below the inflow depth
                  if (k < n_levels)
                    inlet_slots.push_back({x, static_cast<std::uint64_t>(j * n_levels + k),
                                           static_cast<std::uint64_t>(i + nb)});
                  continue;
                }
              if (end)
                {
                  // outlet buffer: the still water goes on into it
                  if (in_buf && k < nh && !in_structure(i, j, k))
                    {
                      const double rho = eos.hydrostatic_density(nh * dx - x[dim - 1], g);
                      G.particles.add(x, rho, rho * Vp, outlet);
                    }
                  continue;
                }
              // Water: reservoir (i < nL) to depth d0, channel to depth h0.
              const bool in_reservoir = i < nL && i < nw_water_end;
              const long depth_cells  = in_reservoir ? nd : (i < nL ? 0 : nh);
              if (k < depth_cells && !in_structure(i, j, k))
                {
                  const double depth = (in_reservoir ? nd : nh) * dx;
                  const double rho   = eos.hydrostatic_density(depth - x[dim - 1], g);
                  G.particles.add(x, rho, rho * Vp, fluid);
                }
            }
    }

    /// Structure-wall particles (after the lattice), then the domain box
    /// and the outflow plane.
    template <int dim>
    void add_structure_walls_and_box(DamBreakGeometry<dim> &G, const LatticeSizes &sz,
                                     const double L, const double Lc, const double W,
                                     const TaitEOS &eos, const OpenEnds &ends,
                                     const StructureSites &structures)
    {
      const bool   open_end = sz.open_end;
      const double dx       = sz.dx;
      const int    nl       = sz.nl;
      const int    nb       = sz.nb;
      const double Vp       = sz.Vp;
      // structure walls: after the lattice, before the inlet slots (whose ids
      // come last: the inlet numbers its births from there)
      for (const auto &s : structures.sites)
        {
          if (!s.wall)
            continue;
          Vec<dim> x;
          x[0]       = -L + (s.index[0] + 0.5) * dx;
          x[dim - 1] = (s.index[2] + 0.5) * dx;
          if constexpr (dim == 3)
            x[1] = (s.index[1] + 0.5) * dx;
          G.particles.add(x, eos.rho0, eos.rho0 * Vp, wall);
          G.particles.body.back() = s.body;
          G.particles.normal[0].back()       = s.normal[0];
          G.particles.normal[dim - 1].back() = s.normal[2];
          if constexpr (dim == 3)
            G.particles.normal[1].back() = s.normal[1];
        }
      const double thick = nl * dx;
      G.box_low.fill(-std::numeric_limits<double>::infinity());
      G.box_high.fill(std::numeric_limits<double>::infinity());
      G.box_low[0]       = ends.inlet ? -L - nb * dx - dx : -L - thick;
      G.box_high[0]      = open_end ? std::numeric_limits<double>::infinity() :
                           ends.outlet ? Lc + nb * dx + dx : Lc + thick;
      G.box_low[dim - 1] = -thick;
      if constexpr (dim == 3)
        {
          G.box_low[1]  = -thick;
          G.box_high[1] = W + thick;
        }
      G.outflow_x = open_end ? Lc : std::numeric_limits<double>::infinity();
    }

    /// The open ends: the inlet (its slots' particles, ids after all others)
    /// and the outlet.
    template <int dim>
    void add_open_boundaries(DamBreakGeometry<dim> &G, const LatticeSizes &sz,
                             const std::vector<InletSlot<dim>> &inlet_slots, const double L,
                             const double Lc, const TaitEOS &eos, const OpenEnds &ends)
    {
      const double dx       = sz.dx;
      const int    nb       = sz.nb;
      const long   nW       = sz.nW;
      const long   nh       = sz.nh;
      const long   n_levels = sz.n_levels;
      const double g        = sz.g;
      const double Vp       = sz.Vp;
      if (ends.inlet)
        {
          OpenBoundary b;
          b.side    = OpenBoundary::upstream;
          b.plane   = -L;
          b.layers  = nb;
          b.depth   = nb * dx;
          b.profile = ends.profile;
          b.z0      = ends.z0;
          b.set_state({ends.inlet_depth, ends.inlet_velocity}, dx);
          b.id_base     = G.particles.size();
          b.n_slots     = static_cast<std::uint64_t>(nW * n_levels);
          for (const auto &s : inlet_slots)
            {
              const double z      = s.x[dim - 1];
              const bool   active = z < b.state.h;
              const double rho =
                active ? eos.hydrostatic_density(b.state.h - z, g) : eos.rho0;
              G.particles.add(s.x, rho, rho * Vp, active ? inlet : dormant);
              G.particles.id.back() = b.id_base + s.slot + b.n_slots * s.generation;
              G.particles.v[0].back()      = b.u_at(z);
              G.particles.v_half[0].back() = b.u_at(z);
            }
          G.boundaries.push_back(b);
        }
      if (ends.outlet)
        {
          OpenBoundary b;
          b.side   = OpenBoundary::downstream;
          b.plane  = Lc;
          b.layers = nb;
          b.depth  = nb * dx;
          b.set_state({nh * dx, 0.0}, dx);
          b.dry_fluid = nh == 0;
          G.boundaries.push_back(b);
        }
    }

    /// Generic lattice filler: cells (i[, j], k) of size dx, centre at
    /// (x0 + (i + 1/2) dx, ...). Solid cells become walls; water cells fluid;
    /// open ends get buffer zones (open_boundary.h).
    template <int dim>
    DamBreakGeometry<dim> fill(const double L, const double Lc, const double W, const double d0,
                               const double h0, const ChannelEnd channel_end,
                               const double water_end, const SphParameters &sph,
                               const TaitEOS &eos, const OpenEnds &ends,
                               const StructureSites &structures)
    {
      DamBreakGeometry<dim>       G;
      const LatticeSizes          sz =
        lattice_sizes(G, L, Lc, W, d0, h0, channel_end, water_end, sph, ends);
      std::vector<InletSlot<dim>> inlet_slots;
      fill_lattice(G, inlet_slots, sz, L, eos, ends, structures);
      add_structure_walls_and_box(G, sz, L, Lc, W, eos, ends, structures);
      add_open_boundaries(G, sz, inlet_slots, L, Lc, eos, ends);
      return G;
    }
  } // namespace

  template <int dim>
  DamBreakGeometry<dim> make_dam_break_geometry(const DamBreakParameters &db,
                                                const SphParameters &sph, const TaitEOS &eos,
                                                const OpenEnds &ends,
                                                const StructureSites &structures)
  {
    // open_end decides open against wall (older callers set only it)
    const ChannelEnd end = db.channel_end == ChannelEnd::outflow ? ChannelEnd::outflow :
                           db.open_end ? ChannelEnd::open : ChannelEnd::wall;
    return fill<dim>(db.reservoir_length, db.channel_length, db.channel_width,
                     db.impoundment_depth, db.still_water_depth, end, 0.0, sph, eos, ends,
                     structures);
  }

  template <int dim>
  DamBreakGeometry<dim> make_tank_geometry(const double length, const double width,
                                           const double depth, const double water_length,
                                           const SphParameters &sph, const TaitEOS &eos,
                                           const StructureSites &structures)
  {
    // A tank is a "reservoir" of the water column's length and a closed
    // "channel" for the rest; no still water.
    return fill<dim>(water_length, length - water_length, width, depth, 0.0, ChannelEnd::wall, 0.0, sph,
                     eos, OpenEnds{}, structures);
  }

  template <int dim>
  DamBreakGeometry<dim> make_periodic_channel_geometry(const PeriodicChannelParameters &channel,
                                                       const double width,
                                                       const SphParameters &sph,
                                                       const TaitEOS &eos)
  {
    DamBreakGeometry<dim> G;
    const double          dx = sph.particle_spacing;
    const double          l  = sph.smoothing_length_ratio * dx;
    const int nl = sph.wall_layers > 0 ? sph.wall_layers : static_cast<int>(std::ceil(2.0 * l / dx));
    G.wall_layers  = nl;
    const long nL  = std::max(1L, std::lround(channel.length / dx));
    const long nW  = dim == 3 ? std::max(1L, std::lround(width / dx)) : 1;
    const long nh  = std::max(1L, std::lround(channel.depth / dx));
    const long top = 2 * nh; // side walls: twice the depth
    G.wall_top     = top * dx;
    const double g  = gravity_components(sph).normal;
    const double Vp = std::pow(dx, dim);
    const long   j_lo = dim == 3 ? -nl : 0, j_hi = dim == 3 ? nW + nl : 1;
    for (long i = 0; i < nL; ++i)
      for (long j = j_lo; j < j_hi; ++j)
        for (long k = -nl; k < top; ++k)
          {
            Vec<dim> x;
            x[0]       = (i + 0.5) * dx;
            x[dim - 1] = (k + 0.5) * dx;
            if constexpr (dim == 3)
              x[1] = (j + 0.5) * dx;
            const bool side = dim == 3 && (j < 0 || j >= nW);
            if (k < 0 || side)
              {
                G.particles.add(x, eos.rho0, eos.rho0 * Vp, wall);
                // surface layers: the floor's and the side walls' normals
                // (corner particles get none, as in fill())
                if (k == -1 && !side)
                  G.particles.normal[dim - 1].back() = 1.0;
                else if (dim == 3 && k >= 0 && (j == -1 || j == nW))
                  G.particles.normal[1 % dim].back() = j == -1 ? 1.0 : -1.0;
              }
            else if (k < nh)
              {
                const double rho = eos.hydrostatic_density(nh * dx - x[dim - 1], g);
                G.particles.add(x, rho, rho * Vp, fluid);
                G.particles.v[0].back()      = channel.initial_velocity;
                G.particles.v_half[0].back() = channel.initial_velocity;
              }
          }
    const double thick = nl * dx;
    G.box_low.fill(-std::numeric_limits<double>::infinity());
    G.box_high.fill(std::numeric_limits<double>::infinity());
    G.box_low[dim - 1] = -thick;
    if constexpr (dim == 3)
      {
        G.box_low[1]  = -thick;
        G.box_high[1] = nW * dx + thick;
      }
    G.outflow_x = std::numeric_limits<double>::infinity();
    G.periodic  = true;
    G.period_x0 = 0.0;
    G.period_x1 = nL * dx;
    return G;
  }

  template DamBreakGeometry<2> make_periodic_channel_geometry<2>(const PeriodicChannelParameters &,
                                                                 double, const SphParameters &,
                                                                 const TaitEOS &);
  template DamBreakGeometry<3> make_periodic_channel_geometry<3>(const PeriodicChannelParameters &,
                                                                 double, const SphParameters &,
                                                                 const TaitEOS &);
  template DamBreakGeometry<2> make_dam_break_geometry<2>(const DamBreakParameters &,
                                                          const SphParameters &, const TaitEOS &,
                                                          const OpenEnds &, const StructureSites &);
  template DamBreakGeometry<3> make_dam_break_geometry<3>(const DamBreakParameters &,
                                                          const SphParameters &, const TaitEOS &,
                                                          const OpenEnds &, const StructureSites &);
  template DamBreakGeometry<2> make_tank_geometry<2>(double, double, double, double,
                                                     const SphParameters &, const TaitEOS &,
                                                     const StructureSites &);
  template DamBreakGeometry<3> make_tank_geometry<3>(double, double, double, double,
                                                     const SphParameters &, const TaitEOS &,
                                                     const StructureSites &);
} // namespace tsunamix::sph
