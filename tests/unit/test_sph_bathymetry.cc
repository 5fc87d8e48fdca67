// The SPH over a bed of Bathymetry/File (sph/bathymetry_geometry.h,
// docs/theory.md "Bathymetry"): the lattice follows the bed with no hole in
// the wall the kernel sees (a sloping beach and a vertical step, 2D and 3D),
// the bed's surface layer carries the bed's normal, the sea fills the bed
// below the still level and carries the solitary wave's NLSW velocity, and
// still water over a sloping beach stays still.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "common/coastal.h"
#include "common/run_parameters.h"
#include "sph/bathymetry_geometry.h"
#include "sph/probes.h"
#include "sph/sph_system.h"

using namespace tsunamix;

namespace
{
  SphParameters beach_sph(const double dx)
  {
    SphParameters s;
    s.particle_spacing = dx;
    s.speed_of_sound   = 15.0;
    s.threads          = 1;
    return s;
  }

  /// a flat sea bed at z = -d for x < x_toe, then a plane beach of slope 1/cot
  sph::CoastalSea beach(const double d, const double x_toe, const double cot, const double x0,
                        const double x1)
  {
    sph::CoastalSea sea;
    sea.bed = [=](const double x, double) { return x < x_toe ? -d : -d + (x - x_toe) / cot; };
    sea.x0  = x0;
    sea.x1  = x1;
    sea.still_water_level = 0;
    return sea;
  }

  /// Every lattice site of a column within the kernel support of a fluid
  /// particle that lies below that column's bed holds a wall particle: the
  /// kernel sees no hole in the bed. Returns the number of holes.
  template <int dim>
  int holes(const sph::DamBreakGeometry<dim> &G, const sph::CoastalSea &sea, const double dx,
            const double support)
  {
    const long nX = static_cast<long>(std::floor((sea.x1 - sea.x0) / dx + 1e-9));
    const long nY = dim == 3 ? static_cast<long>(std::floor((sea.y1 - sea.y0) / dx + 1e-9)) : 1;
    std::map<std::tuple<long, long, long>, int> sites; // (i, j, k) of every particle
    auto key = [&](const std::size_t n) {
      const double x = G.particles.x[0][n], y = dim == 3 ? G.particles.x[1 % dim][n] : 0.0;
      const long   i = std::lround((x - sea.x0) / dx - 0.5);
      const long   j = dim == 3 ? std::lround((y - sea.y0) / dx - 0.5) : 0;
      const double zb = sea.bed(sea.x0 + (std::clamp(i, 0L, nX - 1) + 0.5) * dx,
                                dim == 3 ? sea.y0 + (std::clamp(j, 0L, nY - 1) + 0.5) * dx : 0.0);
      return std::make_tuple(i, j, std::lround((G.particles.x[dim - 1][n] - zb) / dx - 0.5));
    };
    for (std::size_t n = 0; n < G.particles.size(); ++n)
      sites[key(n)] = G.particles.kind[n];
    const long r  = static_cast<long>(std::ceil(support / dx));
    int        missing = 0;
    for (std::size_t n = 0; n < G.particles.size(); ++n)
      {
        if (G.particles.kind[n] != sph::fluid)
          continue;
        const double z = G.particles.x[dim - 1][n];
        const auto [i, j, k] = key(n);
        for (long di = -r; di <= r; ++di)
          for (long dj = (dim == 3 ? -r : 0); dj <= (dim == 3 ? r : 0); ++dj)
            {
              const long ii = std::clamp(i + di, 0L, nX - 1), jj = std::clamp(j + dj, 0L, nY - 1);
              const double x  = sea.x0 + (ii + 0.5) * dx;
              const double zb = sea.bed(x, dim == 3 ? sea.y0 + (jj + 0.5) * dx : 0.0);
              // the sites of column (i + di, j + dj) below its bed within the support
              for (long kk = -1; zb + (kk + 0.5) * dx > z - support; --kk)
                {
                  const double dz = zb + (kk + 0.5) * dx - z;
                  if (di * di * dx * dx + dj * dj * dx * dx + dz * dz >= support * support)
                    continue;
                  const auto s = sites.find({i + di, j + dj, kk});
                  if (s == sites.end() || s->second != sph::wall)
                    ++missing;
                }
            }
      }
    return missing;
  }
} // namespace

TEST(SphBathymetry, TheBedHasNoHoleTheKernelSees)
{
  const double dx  = 0.01;
  const auto   sph = beach_sph(dx);
  const sph::TaitEOS eos(sph.reference_density, sph.speed_of_sound, sph.gamma);
  const double support = 2.0 * sph.smoothing_length_ratio * dx;
  // a 1:5 beach, and a bed with a vertical step of 0.1 m (ten spacings)
  auto slope = beach(0.2, -0.5, 5.0, -1.0, 0.4);
  auto step  = slope;
  step.bed   = [](const double x, double) { return x < 0 ? -0.2 : -0.1; };
  for (const auto &sea : {slope, step})
    {
      const auto G = sph::make_bathymetry_geometry<2>(sea, sph, eos);
      EXPECT_EQ(holes(G, sea, dx, support), 0);
      // fluid only above the bed and below the level, hydrostatic, at rest
      std::size_t n_fluid = 0;
      for (std::size_t n = 0; n < G.particles.size(); ++n)
        if (G.particles.kind[n] == sph::fluid)
          {
            ++n_fluid;
            const double x = G.particles.x[0][n], z = G.particles.x[1][n];
            EXPECT_GT(z - sea.bed(x, 0), 0.0);
            EXPECT_LE(z, 1e-12); // a column holds lround(d / dx) layers: centres at or below the level
            EXPECT_EQ(G.particles.v[0][n], 0.0);
          }
      // the columns' water: lround(d / dx) layers where the bed is below the level
      long expected = 0;
      for (long i = 0; i < std::lround(1.4 / dx); ++i)
        expected += std::max(0L, std::lround(-sea.bed(-1.0 + (i + 0.5) * dx, 0) / dx));
      EXPECT_EQ(static_cast<long>(n_fluid), expected);
    }
  // a cliff of 0.7 m (70 spacings): its riser is a wall all the way down
  sph::CoastalSea cliff = step;
  cliff.bed = [](const double x, double) { return x < 0 ? -0.2 : 0.5; };
  const auto G = sph::make_bathymetry_geometry<2>(cliff, sph, eos);
  EXPECT_EQ(holes(G, cliff, dx, support), 0);
}

TEST(SphBathymetry, TheBedSurfaceCarriesTheBedNormal)
{
  const double       dx  = 0.01;
  const auto         sph = beach_sph(dx);
  const sph::TaitEOS eos(sph.reference_density, sph.speed_of_sound, sph.gamma);
  const auto         sea = beach(0.2, -0.5, 5.0, -1.0, 0.4);
  const auto         G   = sph::make_bathymetry_geometry<2>(sea, sph, eos);
  int                on_slope = 0, on_flat = 0;
  for (std::size_t n = 0; n < G.particles.size(); ++n)
    {
      const double nx = G.particles.normal[0][n], nz = G.particles.normal[1][n];
      if (G.particles.kind[n] != sph::wall || (nx == 0 && nz == 0) || nz == 0)
        continue;
      const double x = G.particles.x[0][n];
      EXPECT_NEAR(nx * nx + nz * nz, 1.0, 1e-12);
      // the surface layer lies dx/2 under the bed of its column
      EXPECT_NEAR(G.particles.x[1][n], sea.bed(x, 0) - 0.5 * dx, 1e-12);
      if (x > -0.5 + dx && x < 0.4 - dx)
        {
          ++on_slope;
          EXPECT_NEAR(nx, -1.0 / std::sqrt(26.0), 1e-12);
          EXPECT_NEAR(nz, 5.0 / std::sqrt(26.0), 1e-12);
        }
      else if (x < -0.5 - dx)
        {
          ++on_flat;
          EXPECT_NEAR(nz, 1.0, 1e-12);
        }
    }
  EXPECT_EQ(on_slope, 88); // columns -0.5 + dx < x < 0.4 - dx
  EXPECT_EQ(on_flat, 49);
}

TEST(SphBathymetry, SolitaryWaveStartsWithItsShallowWaterVelocity)
{
  const double       dx  = 0.01, d = 0.2, H = 0.02;
  const auto         sph = beach_sph(dx);
  const sph::TaitEOS eos(sph.reference_density, sph.speed_of_sound, sph.gamma);
  auto               sea = beach(d, 1.0, 5.0, -3.0, 2.0);
  sea.wave = coastal::SolitaryWave{H, d, -1.0, 9.81};
  const auto G = sph::make_bathymetry_geometry<2>(sea, sph, eos);
  double     top_at_crest = -1e9, u_max = 0;
  for (std::size_t n = 0; n < G.particles.size(); ++n)
    {
      if (G.particles.kind[n] != sph::fluid)
        continue;
      const double x = G.particles.x[0][n], z = G.particles.x[1][n];
      EXPECT_DOUBLE_EQ(G.particles.v[0][n], sea.wave->velocity(x, -sea.bed(x, 0)));
      EXPECT_DOUBLE_EQ(G.particles.v_half[0][n], G.particles.v[0][n]);
      u_max = std::max(u_max, G.particles.v[0][n]);
      if (std::abs(x + 1.0) < dx)
        top_at_crest = std::max(top_at_crest, z);
      // each particle's volume is dx dz, dz = h / m over its column's depth h
      const double h = -sea.bed(x, 0) + sea.wave->elevation(x);
      const double dz = h / std::lround(h / dx);
      EXPECT_NEAR(G.particles.mass[n] / G.particles.rho[n], dx * dz, 1e-15);
      // continuity on the flat bed: w = -(z - z_b) du/dx
      if (x < 1.0)
        {
          const double e = 1e-6;
          const double dudx =
            (sea.wave->velocity(x + e, d) - sea.wave->velocity(x - e, d)) / (2 * e);
          EXPECT_NEAR(G.particles.v[1][n], -(z + d) * dudx, 1e-5) << x << " " << z;
        }
    }
  // the crest column holds round((d + H) / dx) layers over the depth d + H
  const long m = std::lround((d + H) / dx);
  EXPECT_NEAR(top_at_crest, -d + (m - 0.5) * (d + H) / m, 1e-5); // the column is dx/2 off the crest
  EXPECT_NEAR(u_max, sea.wave->velocity(-1.0, d), 1e-3 * u_max);
}

namespace
{
  /// The largest fluid speed after @p t_end of still water over @p sea.
  template <int dim>
  double still_water_speed(const sph::CoastalSea &sea, const double dx, const double t_end,
                           double &mass_drift, double &rms)
  {
    const auto sph = beach_sph(dx);
    omp_set_num_threads(1);
    sph::SphSystem<dim> system(sph, dx);
    auto                G = sph::make_bathymetry_geometry<dim>(sea, sph, system.eos());
    system.set_box(G.box_low, G.box_high);
    system.set_outflow_x(G.outflow_x);
    system.set_open_boundaries(G.boundaries);
    system.initialise(std::move(G.particles));
    const double m0 = system.fluid_mass();
    double       t  = 0;
    while (t < t_end - 1e-12)
      {
        const double dt = std::min(system.stable_time_step(), t_end - t);
        system.step(dt);
        t += dt;
      }
    mass_drift = std::abs(system.fluid_mass() - m0) / m0;
    double      vmax = 0, sum = 0;
    std::size_t n    = 0;
    const auto &P    = system.particles();
    for (std::size_t i = 0; i < system.n_owned(); ++i)
      if (P.kind[i] == sph::fluid)
        {
          double v2 = 0;
          for (int c = 0; c < dim; ++c)
            v2 += P.v[c][i] * P.v[c][i];
          vmax = std::max(vmax, std::sqrt(v2));
          sum += v2;
          ++n;
        }
    rms = std::sqrt(sum / n);
    return vmax;
  }
} // namespace

TEST(SphBathymetry, StillWaterOverABeachStaysStill)
{
  // 2D: 0.1 m of water over a 1:5 beach; the largest and the rms speed after
  // 1 s, in units of the still water's sqrt(g d) = 0.99 m/s. Measured (and
  // the bounds' reason): the largest is at the free surface near the
  // shoreline, where the water thins below two spacings, 5.0 % (2D) and
  // 7.4 % (3D); over a flat bed the same start gives about 2 %; the rms is
  // 0.6 % (2D) and 1.1 % (3D). A hole in the bed would let the water fall through it at
  // sqrt(g dx) ~ 30 % and lose particles (the mass drift).
  const double d = 0.1, dx = 0.01, c = std::sqrt(9.81 * d);
  double       drift = 1, rms = 1;
  const double v2 = still_water_speed<2>(beach(d, -0.3, 5.0, -0.8, 0.3), dx, 1.0, drift, rms);
  EXPECT_EQ(drift, 0.0);
  EXPECT_LT(v2 / c, 0.1) << v2;
  EXPECT_LT(rms / c, 0.01) << rms;
  // 3D: the same beach, skewed across a 0.1 m wide channel (the bed falls 2 cm
  // across it), 0.3 s
  auto sea3 = beach(d, -0.3, 5.0, -0.6, 0.2);
  sea3.bed  = [](const double x, const double y) {
    return (x < -0.3 ? -0.1 : -0.1 + (x + 0.3) / 5.0) - 0.2 * y;
  };
  sea3.y0 = 0;
  sea3.y1 = 0.1;
  const auto G = sph::make_bathymetry_geometry<3>(sea3, beach_sph(dx),
                                                  sph::TaitEOS(1000.0, 15.0, 7.0));
  EXPECT_EQ(holes(G, sea3, dx, 2.0 * beach_sph(dx).smoothing_length_ratio * dx), 0);
  const double v3 = still_water_speed<3>(sea3, dx, 0.3, drift, rms);
  EXPECT_EQ(drift, 0.0);
  EXPECT_LT(v3 / c, 0.1) << v3;
  EXPECT_LT(rms / c, 0.02) << rms; // 1.1 % measured
}

TEST(SphBathymetry, CoupledInletStandsOnTheBed)
{
  // the SPH of a coupled coastal run starts at x_i = -0.5 m on the 1:5 beach
  // (0.2 m of still water there): the inlet buffer's floor and slots sit on
  // the bed of the first column, its state measured from that bed
  const double       dx  = 0.01;
  const auto         sph = beach_sph(dx);
  const sph::TaitEOS eos(sph.reference_density, sph.speed_of_sound, sph.gamma);
  auto               sea = beach(0.3, -0.5, 5.0, -0.5, 0.5);
  sph::OpenEnds      ends;
  ends.inlet           = true;
  ends.inlet_depth     = 0.3;
  ends.inlet_velocity  = 0.1;
  ends.max_inlet_depth = 0.3;
  const auto G = sph::make_bathymetry_geometry<2>(sea, sph, eos, ends);
  ASSERT_EQ(G.boundaries.size(), 1u);
  const auto  &b     = G.boundaries[0];
  const double z_bed = sea.bed(-0.5 + 0.5 * dx, 0);
  EXPECT_EQ(b.side, sph::OpenBoundary::upstream);
  EXPECT_EQ(b.plane, -0.5);
  EXPECT_DOUBLE_EQ(b.bed, z_bed);
  EXPECT_DOUBLE_EQ(b.state.h, 0.3);
  int active = 0, dormant = 0;
  for (std::size_t n = 0; n < G.particles.size(); ++n)
    {
      const double x = G.particles.x[0][n], z = G.particles.x[1][n];
      const auto   k = G.particles.kind[n];
      if (k == sph::inlet || k == sph::dormant)
        {
          EXPECT_LT(x, b.plane);
          EXPECT_GT(x, b.plane - b.depth);
          EXPECT_GT(z, z_bed);
          (k == sph::inlet ? active : dormant) += 1;
          EXPECT_EQ(k == sph::inlet, z - z_bed < 0.3);
          EXPECT_DOUBLE_EQ(G.particles.v[0][n], b.u_at(z - z_bed));
        }
      if (k == sph::wall && x < b.plane)
        {
          EXPECT_LT(z, z_bed); // the buffer's floor, no wall at the seaward end
        }
    }
  EXPECT_EQ(active, b.layers * 30); // 30 levels below h = 0.3 m in each of the buffer's columns
  EXPECT_GT(dormant, 0);
  EXPECT_GT(G.box_low[0], b.plane - b.depth - 2 * dx);
}
