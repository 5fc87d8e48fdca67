// Structures: lattice sites from the geometry (geometry/structure_geometry.cc) and
// their particles in the dam-break geometry (sph/dam_break_geometry.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "geometry/structure_geometry.h"
#include "common/errors.h"
#include "common/run_parameters.h"
#include "sph/dam_break_geometry.h"

using namespace tsunamix;

namespace
{
  /// A tank -0.3 <= x <= 0.3, water 0.3 m deep, dx = 0.01 m, with one square
  /// of side @p side (m) whose lower left corner is at (x0, z0).
  RunParameters tank_with_square(const double side, const double x0, const double z0)
  {
    RunParameters p;
    p.dam_break.reservoir_length  = 0.3;
    p.dam_break.channel_length    = 0.3;
    p.dam_break.impoundment_depth = 0.3;
    p.dam_break.still_water_depth = 0.3;
    p.dam_break.channel_end       = ChannelEnd::wall;
    p.dam_break.open_end          = false;
    p.sph.particle_spacing        = 0.01;
    const auto file = std::filesystem::temp_directory_path() / "tsunamix_square.xz";
    std::ofstream(file) << "0 0\n" << side << " 0\n" << side << " " << side << "\n0 " << side
                        << "\n0 0\n";
    p.structures.files   = {file.string()};
    p.structures.names   = {"sq"};
    p.structures.offsets = {{x0, z0}};
    return p;
  }
} // namespace

TEST(Structures, SquareSitesWallLayersAndNormals)
{
  // 0.2 m square = 20 x 20 sites; 5 wall layers (ceil(2 x 2.1)): the inner
  // 10 x 10 stay empty; the surface layer has 4 x 18 edge sites with an
  // axis normal pointing out and 4 corner sites with none
  const auto S = geometry::make_structure_sites(tank_with_square(0.2, -0.1, 0.05));
  ASSERT_EQ(S.n_structures(), 1u);
  EXPECT_EQ(S.sites.size(), 400u);
  std::size_t n_wall = 0, n_normal = 0, n_corner = 0;
  for (const auto &s : S.sites)
    {
      n_wall += s.wall;
      const double n2 = s.normal[0] * s.normal[0] + s.normal[2] * s.normal[2];
      const long   i = s.index[0] - 20, k = s.index[2] - 5; // from the square's corner
      const bool   edge_i = i == 0 || i == 19, edge_k = k == 0 || k == 19;
      if (n2 > 0)
        {
          ++n_normal;
          EXPECT_NEAR(n2, 1.0, 1e-12);
          if (i == 0)
            EXPECT_EQ(s.normal[0], -1.0);
          if (k == 19)
            EXPECT_EQ(s.normal[2], 1.0);
          EXPECT_TRUE(edge_i != edge_k);
        }
      else if (edge_i && edge_k)
        ++n_corner;
    }
  EXPECT_EQ(n_wall, 300u);
  EXPECT_EQ(n_normal, 72u);
  EXPECT_EQ(n_corner, 4u);
  EXPECT_DOUBLE_EQ(S.reference[0][0], 0.0);
  EXPECT_DOUBLE_EQ(S.reference[0][2], 0.05);
}

TEST(Structures, GeometryHasStructureWallsAndNoFluidInside)
{
  const auto p = tank_with_square(0.2, -0.1, 0.05);
  const auto S = geometry::make_structure_sites(p);
  const sph::TaitEOS eos(1000, 20, 7);
  const auto plain = sph::make_dam_break_geometry<2>(p.dam_break, p.sph, eos);
  const auto G     = sph::make_dam_break_geometry<2>(p.dam_break, p.sph, eos, {}, S);
  EXPECT_EQ(G.particles.count(sph::fluid), plain.particles.count(sph::fluid) - 400);
  EXPECT_EQ(G.particles.count(sph::wall), plain.particles.count(sph::wall) + 300);
  std::size_t n_body = 0;
  for (std::size_t i = 0; i < G.particles.size(); ++i)
    {
      const double x = G.particles.x[0][i], z = G.particles.x[1][i];
      const bool   inside = x > -0.1 && x < 0.1 && z > 0.05 && z < 0.25;
      if (G.particles.kind[i] == sph::fluid)
        EXPECT_FALSE(inside) << x << " " << z;
      if (G.particles.body[i] == 1)
        {
          ++n_body;
          EXPECT_TRUE(inside);
          EXPECT_EQ(G.particles.kind[i], sph::wall);
        }
    }
  EXPECT_EQ(n_body, 300u);
}

TEST(Structures, BadPlacementIsInputError)
{
  EXPECT_THROW(geometry::make_structure_sites(tank_with_square(0.1, -0.05, -0.01)), InputError); // bed
  EXPECT_THROW(geometry::make_structure_sites(tank_with_square(0.1, 0.25, 0.1)), InputError);  // end wall
  EXPECT_THROW(geometry::make_structure_sites(tank_with_square(0.1, 1.0, 0.1)), InputError);   // outside
  EXPECT_NO_THROW(geometry::make_structure_sites(tank_with_square(0.1, -0.05, 0.0)));          // on the bed
}

TEST(Structures, CubeInOffObjStlGivesTheSameSites)
{
  // a 0.1 m cube at dx = 0.02 m: 5 x 5 x 5 sites, all wall (5 layers)
  RunParameters p;
  p.dimension                   = 3;
  p.dam_break.reservoir_length  = 0.15;
  p.dam_break.channel_length    = 0.15;
  p.dam_break.channel_width     = 0.3;
  p.dam_break.impoundment_depth = 0.24;
  p.sph.particle_spacing        = 0.02;
  p.structures.names   = {"cube"};
  p.structures.offsets = {{-0.05, 0.1, 0.06}};
  const auto dir = std::filesystem::temp_directory_path();
  const double v[8][3] = {{0, 0, 0}, {.1, 0, 0}, {.1, .1, 0}, {0, .1, 0},
                          {0, 0, .1}, {.1, 0, .1}, {.1, .1, .1}, {0, .1, .1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  {
    std::ofstream off(dir / "tsunamix_cube.off"), obj(dir / "tsunamix_cube.obj"),
      stl(dir / "tsunamix_cube.stl");
    off << "OFF\n8 6 0\n";
    for (const auto &x : v)
      {
        off << x[0] << " " << x[1] << " " << x[2] << "\n";
        obj << "v " << x[0] << " " << x[1] << " " << x[2] << "\n";
      }
    stl << "solid cube\n";
    for (const auto &q : quads)
      {
        off << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
        obj << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
        for (const auto &t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}})
          {
            stl << "facet normal 0 0 0\nouter loop\n";
            for (const int k : t)
              stl << "vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
            stl << "endloop\nendfacet\n";
          }
      }
    stl << "endsolid cube\n";
  }
  std::vector<std::vector<std::array<long, 3>>> sets;
  for (const char *ext : {".off", ".obj", ".stl"})
    {
      p.structures.files = {(dir / (std::string("tsunamix_cube") + ext)).string()};
      const auto S       = geometry::make_structure_sites(p);
      std::vector<std::array<long, 3>> idx;
      std::size_t                      n_normal = 0;
      for (const auto &s : S.sites)
        {
          EXPECT_TRUE(s.wall);
          idx.push_back(s.index);
          const double n2 = s.normal[0] * s.normal[0] + s.normal[1] * s.normal[1] +
                            s.normal[2] * s.normal[2];
          if (n2 > 0)
            {
              ++n_normal;
              EXPECT_NEAR(n2, 1.0, 1e-9) << ext;
            }
        }
      EXPECT_EQ(S.sites.size(), 125u) << ext;
      // the face centres' 3 x 3 sites on each of the 6 faces; edges and corners none
      EXPECT_EQ(n_normal, 54u) << ext;
      EXPECT_DOUBLE_EQ(S.reference[0][2], 0.06);
      sets.push_back(idx);
    }
  EXPECT_EQ(sets[0], sets[1]);
  EXPECT_EQ(sets[0], sets[2]);
}
