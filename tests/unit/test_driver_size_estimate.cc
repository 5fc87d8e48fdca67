// The size of a run before it is allocated (sph/size_estimate.h,
// app/solver_factory.h), against hand-counted layouts.
#include <gtest/gtest.h>

#include "app/solver_factory.h"
#include "sph/size_estimate.h"

using namespace tsunamix;

namespace
{
  /// dx 0.1 m, 2 wall layers, a 1 m reservoir 0.4 m deep, a dry 2 m channel.
  RunParameters small_tank()
  {
    RunParameters p;
    p.sph.particle_spacing        = 0.1;
    p.sph.wall_layers             = 2;
    p.sph.wall_height_ratio       = 2.0;
    p.dam_break.reservoir_length  = 1.0;
    p.dam_break.impoundment_depth = 0.4;
    p.dam_break.channel_length    = 2.0;
    p.dam_break.still_water_depth = 0.0;
    p.dam_break.channel_width     = 0.5;
    return p;
  }
} // namespace

TEST(DriverSizeEstimate, SphLayout2D)
{
  // walls 8 particles high (2 x 0.4 / 0.1), 3 / 0.1 + 4 x 2 + 20 = 58
  // columns: 58 x 2 + 2 x 2 x 8 = 148 wall particles; 0.4 / 0.01 = 40 fluid
  const auto e = sph::estimate_size(small_tank(), 1);
  EXPECT_NEAR(e.particles, 188.0, 1e-9);
  EXPECT_NEAR(e.bytes_per_node, 188.0 * (200 + 300 + 200), 1e-6);
  EXPECT_NEAR(sph::estimate_size(small_tank(), 2).bytes_per_node, 188.0 * (400 + 300 + 200),
              1e-6);
}

TEST(DriverSizeEstimate, SphLayout3DAndInflow)
{
  RunParameters p = small_tank();
  p.dimension     = 3;
  // 0.5 / 0.1 + 2 x 2 = 9 across; side walls 2 x 2 x 58 x 8 / 9
  const double walls3d = 148.0 + 2 * 2 * 58 * 8 / 9.0;
  const auto   e       = sph::estimate_size(p, 1);
  EXPECT_NEAR(e.particles, (40 + walls3d) * 9, 1e-9);
  EXPECT_NEAR(e.bytes_per_node, e.particles * (200 + 1700 + 200), 1e-6);

  RunParameters q            = small_tank();
  q.dam_break.reservoir_end  = ReservoirEnd::inflow;
  q.inflow.discharge         = 0.1;
  q.end_time                 = 2.0;
  // 0.1 x 2 / 0.01 = 20 brought in, 20 x 1.5 x max(8, 0.2 / 0.1) = 240 in the buffer
  EXPECT_NEAR(sph::estimate_size(q, 1).particles, 188.0 + 20 + 240, 1e-9);
}

TEST(DriverSizeEstimate, EachModeCountsItsSolvers)
{
  RunParameters p = small_tank();
  p.mode          = Mode::sph;
  const auto sph  = app::estimate_size(p, std::nullopt);
  EXPECT_NEAR(sph.particles, 188.0, 1e-9);
  EXPECT_EQ(sph.cells, 0.0);
  p.mode            = Mode::swe;
  p.dimension       = 1;
  p.swe.cell_size   = 0.05;
  const auto swe    = app::estimate_size(p, std::nullopt);
  EXPECT_EQ(swe.particles, 0.0);
  EXPECT_NEAR(swe.cells, 60.0, 1e-9); // 3 m / 0.05 m
  EXPECT_NEAR(swe.bytes_per_node, 60.0 * 3000, 1e-6);
  p.dimension = 2; // 2D: 0.5 / 0.05 = 10 across
  EXPECT_NEAR(app::estimate_size(p, std::nullopt).cells, 600.0, 1e-9);

  app::SizeEstimate d;
  d.particles      = 1234.5;
  d.cells          = 10;
  d.bytes_per_node = 3 * 1048576.0;
  EXPECT_EQ(d.describe(), "1.23e+03 particles, 10 cells, about 3 MiB on this node");
}
