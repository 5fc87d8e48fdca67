// Open boundaries: the characteristic states, the velocity profiles and the
// hydrograph reader (sph/open_boundary.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "sph/open_boundary.h"

using namespace tsunamix;
using namespace tsunamix::sph;

namespace
{
  constexpr double g = 9.81;
  double c(const double h) { return std::sqrt(g * h); }
} // namespace

TEST(OpenBoundaryCharacteristics, InletAtItsOwnStateIsThatState)
{
  for (const SectionState s : {SectionState{0.1, 0.0}, SectionState{0.1, 0.3}, SectionState{0.5, -0.2}})
    {
      const auto b = Characteristics::inlet_state(s, s, g);
      EXPECT_NEAR(b.h, s.h, 1e-14);
      EXPECT_NEAR(b.U, s.U, 1e-14);
    }
}

TEST(OpenBoundaryCharacteristics, SubcriticalInletKeepsIncomingAndOutgoingInvariants)
{
  // a wave reflected from downstream reaches the inlet: the inlet keeps the
  // prescribed R+ and lets the fluid's R- through
  const SectionState prescribed{0.2, 0.4}, fluid{0.26, 0.1};
  const auto         b = Characteristics::inlet_state(prescribed, fluid, g);
  EXPECT_NEAR(b.U + 2 * c(b.h), prescribed.U + 2 * c(prescribed.h), 1e-12);
  EXPECT_NEAR(b.U - 2 * c(b.h), fluid.U - 2 * c(fluid.h), 1e-12);
  // it is neither of the two states
  EXPECT_GT(std::abs(b.h - prescribed.h), 1e-3);
  EXPECT_GT(std::abs(b.h - fluid.h), 1e-3);
}

TEST(OpenBoundaryCharacteristics, SupercriticalInletImposesBoth)
{
  const SectionState prescribed{0.1, 2.0}, fluid{0.3, -0.5};
  const auto         b = Characteristics::inlet_state(prescribed, fluid, g);
  EXPECT_EQ(b.h, prescribed.h);
  EXPECT_EQ(b.U, prescribed.U);
  // a dry fluid side has no outgoing invariant: the prescribed state
  const auto d = Characteristics::inlet_state({0.1, 0.2}, {0.0, 0.0}, g);
  EXPECT_EQ(d.h, 0.1);
}

TEST(OpenBoundaryCharacteristics, DischargeInletGivesTheDischargeAndTheFluidsInvariant)
{
  const double       q = 0.05;
  const SectionState fluid{0.2, 0.2};
  const auto         b = Characteristics::inlet_discharge(q, 0.3, fluid, g);
  EXPECT_NEAR(b.h * b.U, q, 1e-12);
  EXPECT_NEAR(b.U - 2 * c(b.h), fluid.U - 2 * c(fluid.h), 1e-9);
  EXPECT_LT(b.U, c(b.h)); // the subcritical root
  // q at the given depth supercritical: both imposed
  const auto s = Characteristics::inlet_discharge(0.3, 0.1, fluid, g);
  EXPECT_EQ(s.h, 0.1);
  EXPECT_NEAR(s.U, 3.0, 1e-14);
}

TEST(OpenBoundaryCharacteristics, OutletTakesRPlusFromTheFluidAndRMinusFromTheReference)
{
  const SectionState reference{0.1, 0.0};
  // a bore (h = 0.17, U = 0.6) reaches the outlet
  const SectionState fluid{0.17, 0.6};
  const auto         b = Characteristics::outlet_state(fluid, reference, g);
  EXPECT_NEAR(b.U + 2 * c(b.h), fluid.U + 2 * c(fluid.h), 1e-12);
  EXPECT_NEAR(b.U - 2 * c(b.h), reference.U - 2 * c(reference.h), 1e-12);
  // supercritical outflow: both extrapolated
  const SectionState fast{0.05, 1.5};
  const auto         e = Characteristics::outlet_state(fast, reference, g);
  EXPECT_EQ(e.h, fast.h);
  EXPECT_EQ(e.U, fast.U);
  // the reference state itself passes unchanged
  const auto r = Characteristics::outlet_state(reference, reference, g);
  EXPECT_NEAR(r.h, reference.h, 1e-14);
  EXPECT_NEAR(r.U, 0.0, 1e-14);
}

TEST(OpenBoundaryProfiles, DepthMeanIsTheVelocity)
{
  const double h = 0.3, U = 1.2, z0 = 1e-5;
  for (const auto p :
       {VelocityProfile::uniform, VelocityProfile::power_one_seventh, VelocityProfile::log_law})
    {
      // fine midpoint rule of the continuous profile
      const int n   = 200000;
      double    sum = 0;
      for (int k = 0; k < n; ++k)
        sum += profile_velocity(p, (k + 0.5) * h / n, h, U, z0);
      EXPECT_NEAR(sum / n, U, 2e-3 * U) << int(p);
    }
  // non-uniform profiles grow with z
  EXPECT_LT(profile_velocity(VelocityProfile::power_one_seventh, 0.01, h, U, z0),
            profile_velocity(VelocityProfile::power_one_seventh, 0.2, h, U, z0));
  EXPECT_LT(profile_velocity(VelocityProfile::log_law, 0.01, h, U, z0),
            profile_velocity(VelocityProfile::log_law, 0.2, h, U, z0));
}

TEST(OpenBoundaryProfiles, BufferLevelsCarryExactlyTheDepthMean)
{
  // the particle levels z_k = (k + 1/2) dx below h average to U_buffer
  for (const auto p : {VelocityProfile::power_one_seventh, VelocityProfile::log_law})
    {
      OpenBoundary b;
      b.profile      = p;
      const double dx = 0.01;
      b.set_state({0.1234, 0.8}, dx, 0.75);
      const int n = OpenBoundary::levels_below(0.1234, dx);
      EXPECT_EQ(n, 12);
      double sum = 0;
      for (int k = 0; k < n; ++k)
        sum += b.u_at((k + 0.5) * dx);
      EXPECT_NEAR(sum / n, 0.75, 1e-12);
    }
  EXPECT_EQ(OpenBoundary::levels_below(0.1, 0.01), 10);
  EXPECT_EQ(OpenBoundary::levels_below(0.096, 0.01), 10);
  EXPECT_EQ(OpenBoundary::levels_below(0.094, 0.01), 9);
  EXPECT_EQ(OpenBoundary::levels_below(0.004, 0.01), 0);
}

TEST(OpenBoundaryHydrograph, ReadsAndInterpolates)
{
  const auto dir = std::filesystem::temp_directory_path() / "tsunamix_hydrograph_test";
  std::filesystem::create_directories(dir);
  const auto file = (dir / "h.csv").string();
  std::ofstream(file) << "t, depth, velocity\n0, 0.1, 0\n# comment\n2, 0.3, 1.0\n";
  InflowData in;
  in.read_hydrograph(file);
  EXPECT_NEAR(in.depth_at(-1), 0.1, 1e-15);
  EXPECT_NEAR(in.depth_at(1), 0.2, 1e-15);
  EXPECT_NEAR(in.velocity_at(0.5), 0.25, 1e-15);
  EXPECT_NEAR(in.depth_at(5), 0.3, 1e-15); // held after the end
  EXPECT_NEAR(in.discharge_at(1), in.discharge_q, 0); // no column: the constant

  auto fails = [&](const std::string &text, const std::string &what) {
    std::ofstream(file) << text;
    InflowData d;
    try
      {
        d.read_hydrograph(file);
        ADD_FAILURE() << "accepted: " << text;
      }
    catch (const InputError &e)
      {
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("h.csv"), std::string::npos) << e.what();
      }
  };
  fails("", "empty");
  fails("time,depth\n0,1\n", "header must start with 't'");
  fails("t,height\n0,1\n", "unknown column 'height'");
  fails("t,depth\n0,0.1\n0,0.2\n", "times must increase");
  fails("t,depth\n0,abc\n", "not a number");
  fails("t,depth\n0,-0.1\n", "negative");
  fails("t,depth\n0,0.1,3\n", "more values");
  fails("t,depth\n", "no data rows");
  {
    InflowData d;
    d.type = InflowData::discharge;
    std::ofstream(file) << "t,depth\n0,0.1\n";
    EXPECT_THROW(d.read_hydrograph(file), InputError);
  }
  InflowData missing;
  EXPECT_THROW(missing.read_hydrograph((dir / "nope.csv").string()), InputError);
  std::filesystem::remove_all(dir);
}
