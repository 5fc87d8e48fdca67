#pragma once
/**
 * @file particles.h
 * Structure-of-arrays particle storage. Fluid, wall and open-boundary
 * buffer particles live in the same arrays (sorted by cell for locality); a
 * particle that left the domain is marked ParticleKind::gone and compacted
 * away at the next neighbour-list rebuild. Wall particles never move: their
 * velocity slot holds the extrapolated no-slip ghost velocity (Adami et al.
 * 2012). Buffer particles (inlet, outlet) move with the boundary's state and
 * act on the fluid as fluid neighbours; a dormant inlet particle sits above
 * the buffer's free surface and acts on nothing (open_boundary.h).
 */
#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace tsunamix::sph
{
  enum ParticleKind : std::uint8_t
  {
    fluid   = 0,
    wall    = 1,
    gone    = 2,
    inlet   = 3, ///< inlet buffer, below the buffer's free surface
    outlet  = 4, ///< outlet buffer
    dormant = 5  ///< inlet buffer slot above the free surface: no effect
  };

  /// Seen by fluid and wall particles as a fluid neighbour.
  inline bool acts_as_fluid(const std::uint8_t k)
  {
    return k == fluid || k == inlet || k == outlet;
  }
  /// Open-boundary buffer particle (moves with the boundary state).
  inline bool is_buffer(const std::uint8_t k)
  {
    return k == inlet || k == outlet || k == dormant;
  }

  template <int dim>
  struct ParticleSet
  {
    std::array<std::vector<double>, dim> x;      ///< position, m
    std::array<std::vector<double>, dim> v;      ///< velocity (walls: ghost velocity), m/s
    std::array<std::vector<double>, dim> a;      ///< acceleration at the last evaluation
    /// Time integrator = dual: the viscous and wall-law part of a at the last
    /// advection step, held over the acoustic sub-steps (0 otherwise)
    std::array<std::vector<double>, dim> a_slow;
    std::array<std::vector<double>, dim> v_half; ///< leapfrog half-step velocity
    std::array<std::vector<double>, dim> x_build; ///< position at the last pair-list build
    /// Wall particles of the surface layer: unit normal into the fluid (the
    /// surface lies dx/2 from the particle along it); 0 for every other particle.
    std::array<std::vector<double>, dim> normal;
    std::vector<double>        rho;              ///< density, kg/m^3
    std::vector<double>        rho_half;         ///< leapfrog half-step density
    std::vector<double>        drho;             ///< d rho / dt at the last evaluation
    std::vector<double>        p;                ///< pressure, Pa
    std::vector<double>        mass;             ///< kg (2D: kg per m of width)
    std::vector<double>        nu_les;           ///< Smagorinsky eddy viscosity, m^2/s
    /// Outer layer model = mixing-length: the fluid's distance to the nearest
    /// wall surface and to the free surface along the pair graph, m (1e30 =
    /// not known yet; relaxed once per evaluation, docs/theory.md W6)
    std::vector<double>        wall_distance;
    std::vector<double>        surface_distance;
    std::vector<std::uint16_t> n_fluid_neighbours;
    std::vector<std::uint8_t>  kind;
    /// Which solid a wall particle belongs to: 0 = the channel walls, k >= 1
    /// = structure k (subsection Structures); 0 for every other particle.
    std::vector<std::int16_t>  body;
    std::vector<std::uint64_t> id;

    std::size_t size() const { return rho.size(); }

    void resize(const std::size_t n)
    {
      for_each_field([n](auto &field) { field.resize(n); });
    }

    /// Append one particle at rest.
    void add(const std::array<double, dim> &position, const double density, const double m,
             const ParticleKind k)
    {
      for (int d = 0; d < dim; ++d)
        {
          x[d].push_back(position[d]);
          v[d].push_back(0.0);
          a[d].push_back(0.0);
          a_slow[d].push_back(0.0);
          v_half[d].push_back(0.0);
          x_build[d].push_back(position[d]);
          normal[d].push_back(0.0);
        }
      rho.push_back(density);
      rho_half.push_back(density);
      drho.push_back(0.0);
      p.push_back(0.0);
      mass.push_back(m);
      nu_les.push_back(0.0);
      wall_distance.push_back(1e30);
      surface_distance.push_back(1e30);
      n_fluid_neighbours.push_back(0);
      kind.push_back(k);
      body.push_back(0);
      id.push_back(id.size());
    }

    /// Call @p f on every per-particle array (the one list of fields, used by
    /// permute(), checkpoints and anything else that must see them all).
    template <typename F>
    void for_each_field(F &&f)
    {
      for (int d = 0; d < dim; ++d)
        {
          f(x[d]);
          f(v[d]);
          f(a[d]);
          f(a_slow[d]);
          f(v_half[d]);
          f(x_build[d]);
          f(normal[d]);
        }
      f(rho);
      f(rho_half);
      f(drho);
      f(p);
      f(mass);
      f(nu_les);
      f(wall_distance);
      f(surface_distance);
      f(n_fluid_neighbours);
      f(kind);
      f(body);
      f(id);
    }
    template <typename F>
    void for_each_field(F &&f) const
    {
      const_cast<ParticleSet *>(this)->for_each_field(
        [&](auto &field) { f(static_cast<const std::remove_reference_t<decltype(field)> &>(field)); });
    }

    /// Append every particle of @p o (all fields, ids kept).
    void append(const ParticleSet &o)
    {
      std::vector<const void *> fields;
      o.for_each_field([&](const auto &f) { fields.push_back(&f); });
      std::size_t k = 0;
      for_each_field([&](auto &f) {
        using V      = std::remove_reference_t<decltype(f)>;
        const V &from = *static_cast<const V *>(fields[k++]);
        f.insert(f.end(), from.begin(), from.end());
      });
    }

    /// Reorder so that new[i] = old[order[i]] (order may drop entries).
    void permute(const std::vector<std::uint32_t> &order);

    std::size_t count(const ParticleKind k) const
    {
      std::size_t n = 0;
      for (const auto c : kind)
        n += (c == k);
      return n;
    }
  };

  extern template struct ParticleSet<2>;
  extern template struct ParticleSet<3>;
} // namespace tsunamix::sph
