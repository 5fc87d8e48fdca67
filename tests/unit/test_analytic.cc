// Unit tests of common/analytic: the reference numbers of
// docs/analytic.md §8, conservation, continuity and limits.
#include "common/analytic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <vector>

namespace
{
  using namespace tsunamix::analytic;

  constexpr double g = 9.81;

  /// Half a unit of the last printed digit: "equal to the printed precision".
  constexpr double printed(const int decimals)
  {
    double ulp = 1.0;
    for (int i = 0; i < decimals; ++i)
      ulp /= 10.0;
    return 0.5 * ulp;
  }

  /// Composite 5-point Gauss–Legendre over [a, b], split at the given
  /// breakpoints (the profiles are smooth between them) and into n pieces each.
  double integrate(const std::function<double(double)> &fn,
                   const std::vector<double> &points,
                   const int n = 64)
  {
    static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                 0.5384693101056831, 0.9061798459386640};
    static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                 0.4786286704993665, 0.2369268850561891};
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
      {
        const double a = points[k], b = points[k + 1];
        const double h = (b - a) / n;
        for (int i = 0; i < n; ++i)
          {
            const double mid = a + (i + 0.5) * h;
            for (int q = 0; q < 5; ++q)
              sum += 0.5 * h * wg[q] * fn(mid + 0.5 * h * xg[q]);
          }
      }
    return sum;
  }

  /// One row of the two tables of docs/analytic.md §8 (h0 = 0.05 m wet).
  struct TableRow
  {
    double d0;
    double h2, u2, U_stoker, U_montes, bore_time_14;
    double c0, two_c0, front_time_14, negative_time_50, dam_depth, dam_discharge;
  };

  const TableRow table[] = {
    {0.40, 0.17150, 1.3676, 1.93045, 1.93680, 7.252, 1.98091, 3.96182, 3.534, 25.24, 0.1778, 0.23477},
    {0.63, 0.23005, 1.9676, 2.51395, 2.51716, 5.569, 2.48602, 4.97204, 2.816, 20.11, 0.2800, 0.46406},
    {0.82, 0.27281, 2.4006, 2.93929, 2.93920, 4.763, 2.83623, 5.67246, 2.468, 17.63, 0.3644, 0.68910},
  };
  constexpr double h0_wet = 0.05;
} // namespace

// ------------------------------------------------------------ reference tables

TEST(Analytic, StokerTableMatchesReference)
{
  for (const TableRow &row : table)
    {
      SCOPED_TRACE("d0 = " + std::to_string(row.d0));
      const Stoker s(row.d0, h0_wet, g);
      EXPECT_NEAR(s.plateau_depth(), row.h2, printed(5));
      // The table's u2 was evaluated from the rounded h2 (U (1 - h0/h2) with
      // h2 = 0.23005 gives 1.96756; the exact value is 1.967546): one unit.
      EXPECT_NEAR(s.plateau_velocity(), row.u2, 2.0 * printed(4));
      EXPECT_NEAR(s.bore_celerity(), row.U_stoker, printed(5));
      EXPECT_NEAR(montes_bore_celerity(row.d0, h0_wet, g), row.U_montes, printed(5));
      EXPECT_NEAR(s.arrival_time(14.0), row.bore_time_14, printed(3));
      EXPECT_NEAR(arrival_time(14.0, row.d0, h0_wet, 0.0, g), row.bore_time_14, printed(3));
      // Montes within 0.4 % of Stoker for these cases.
      EXPECT_LT(std::abs(montes_bore_celerity(row.d0, h0_wet, g) / s.bore_celerity() - 1.0), 0.004);
      // All three wet cases have h0/d0 < 0.1383: critical flow at the dam.
      EXPECT_TRUE(s.critical_at_dam());
      EXPECT_NEAR(s.depth(0.0, 3.0), row.dam_depth, printed(4));
      EXPECT_NEAR(s.state(0.0, 3.0).discharge(), row.dam_discharge, printed(5));
    }
}

TEST(Analytic, RitterTableMatchesReference)
{
  for (const TableRow &row : table)
    {
      SCOPED_TRACE("d0 = " + std::to_string(row.d0));
      const Ritter r(row.d0, g);
      EXPECT_NEAR(r.c0(), row.c0, printed(5));
      EXPECT_NEAR(wave_celerity(row.d0, g), row.c0, printed(5));
      EXPECT_NEAR(r.front_celerity(), row.two_c0, printed(5));
      EXPECT_NEAR(r.arrival_time(14.0), row.front_time_14, printed(3));
      EXPECT_NEAR(arrival_time(14.0, row.d0, 0.0, 0.0, g), row.front_time_14, printed(3));
      EXPECT_NEAR(r.arrival_time(-50.0), row.negative_time_50, printed(2));
      EXPECT_NEAR(arrival_time(-50.0, row.d0, h0_wet, 0.0, g), row.negative_time_50, printed(2));
      EXPECT_NEAR(r.dam_depth(), row.dam_depth, printed(4));
      EXPECT_NEAR(r.depth(0.0, 1.7), row.dam_depth, printed(4));
      EXPECT_NEAR(r.dam_discharge(), row.dam_discharge, printed(5));
      EXPECT_NEAR(r.state(0.0, 1.7).discharge(), row.dam_discharge, printed(5));
      // h(0) = 4 d0/9 and q(0) = (8/27) d0 c0 to round-off, not just to the table.
      EXPECT_NEAR(r.depth(0.0, 2.3), 4.0 * row.d0 / 9.0, 1e-14);
      EXPECT_NEAR(r.state(0.0, 2.3).discharge(), 8.0 / 27.0 * row.d0 * r.c0(), 1e-14);
    }
}

TEST(Analytic, StokerStatesSatisfyTheThreeRelations)
{
  for (const double d0 : {0.1, 0.4, 0.63, 0.82, 10.0})
    for (const double r : {1e-8, 1e-4, 0.01, 0.1, 0.1383, 0.2, 0.5, 0.9, 0.999})
      {
        const double h0 = r * d0;
        const Stoker s(d0, h0, g);
        const double h2 = s.plateau_depth(), u2 = s.plateau_velocity(), U = s.bore_celerity();
        SCOPED_TRACE("d0 = " + std::to_string(d0) + ", h0/d0 = " + std::to_string(r));
        EXPECT_GT(h2, h0);
        EXPECT_LT(h2, d0);
        EXPECT_NEAR(U * U, g * h2 * (h2 + h0) / (2.0 * h0), 1e-12 * U * U);
        EXPECT_NEAR(u2, U * (1.0 - h0 / h2), 1e-12 * U);
        EXPECT_NEAR(u2 + 2.0 * std::sqrt(g * h2), 2.0 * std::sqrt(g * d0), 1e-12 * s.c0());
        EXPECT_NEAR(bore_celerity_from_plateau(h2, h0, g), U, 1e-12 * U);
        EXPECT_EQ(s.critical_at_dam(), r < 0.1383);
      }
}

// ------------------------------------------------------------ eq. (8)

TEST(Analytic, ImpoundmentDepthFromDischarge)
{
  // Round trip through the Ritter dam-site discharge: Q0 = W (8/27) d0 c0.
  const double W = 1.4;
  for (const double d0 : {0.40, 0.63, 0.82})
    {
      const double Q0 = W * Ritter(d0, g).dam_discharge();
      EXPECT_NEAR(impoundment_depth_from_discharge(Q0, W, g), d0, 1e-14);
    }
  EXPECT_NEAR(impoundment_depth_from_discharge(0.3287, 1.4, g), 0.40, 5e-4);
  EXPECT_DOUBLE_EQ(impoundment_depth_from_discharge(0.0, 1.4, g), 0.0);
  EXPECT_THROW(impoundment_depth_from_discharge(-1.0, 1.4, g), std::invalid_argument);
  EXPECT_THROW(impoundment_depth_from_discharge(1.0, 0.0, g), std::invalid_argument);
}

// ------------------------------------------------------------ Ritter profile

TEST(Analytic, RitterConservesMass)
{
  for (const double d0 : {0.4, 0.82})
    for (const double t : {0.5, 3.0, 10.0})
      {
        const Ritter r(d0, g);
        const double c0 = r.c0(), margin = 2.0;
        const double a = -c0 * t - margin, b = 2.0 * c0 * t;
        const double mass = integrate([&](double x) { return r.depth(x, t); }, {a, -c0 * t, b});
        EXPECT_NEAR(mass, d0 * (c0 * t + margin), 1e-12 * d0 * (c0 * t + margin));
        // Beyond the front nothing.
        EXPECT_EQ(r.depth(b + 1e-9, t), 0.0);
      }
}

TEST(Analytic, RitterIsContinuousAtTheFanEdges)
{
  const Ritter r(0.63, g);
  const double t = 2.0, c0 = r.c0(), eps = 1e-9;
  // Head of the negative wave: reservoir at rest.
  EXPECT_NEAR(r.depth(-c0 * t + eps, t), 0.63, 1e-8);
  EXPECT_NEAR(r.velocity(-c0 * t + eps, t), 0.0, 1e-8);
  EXPECT_EQ(r.depth(-c0 * t - eps, t), 0.63);
  // Front: depth -> 0, velocity -> 2 c0.
  EXPECT_NEAR(r.depth(2.0 * c0 * t - eps, t), 0.0, 1e-8);
  EXPECT_NEAR(r.velocity(2.0 * c0 * t - eps, t), 2.0 * c0, 1e-8);
  // Initial state.
  EXPECT_EQ(r.depth(-1.0, 0.0), 0.63);
  EXPECT_EQ(r.depth(1.0, 0.0), 0.0);
  // Seed eq. (9) in its dimensionless form.
  for (const double x : {-3.0, 0.5, 4.0})
    {
      const double s = 2.0 - x / (t * c0);
      EXPECT_NEAR(r.depth(x, t) / 0.63, s * s / 9.0, 1e-14);
    }
}

TEST(Analytic, ThresholdArrivalTimes)
{
  const double d0 = 0.4, threshold = 0.01, x = 13.85;
  const Ritter r(d0, g);
  const double t_dry = r.arrival_time(x, threshold);
  EXPECT_GT(t_dry, r.arrival_time(x));
  EXPECT_LE(r.depth(x, t_dry * (1.0 - 1e-9)), threshold);
  EXPECT_GT(r.depth(x, t_dry * (1.0 + 1e-9)), threshold);
  EXPECT_EQ(r.arrival_time(x, 0.5 * d0), std::numeric_limits<double>::infinity());

  // Wet bed: the bore (h2 - h0 ~ 0.12 m) is well above the threshold.
  const Stoker s(d0, h0_wet, g);
  EXPECT_DOUBLE_EQ(s.arrival_time(x, threshold), x / s.bore_celerity());
  // A threshold above the bore height is met inside the fan only (here
  // h0 + threshold = h2 + 3 mm < 4 d0/9, so the fan tail passes x = 0.5 m late).
  const double high = s.plateau_depth() - h0_wet + 0.003;
  const double t_high = s.arrival_time(0.5, high);
  EXPECT_GT(t_high, 10.0);
  EXPECT_LE(s.depth(0.5, t_high * (1.0 - 1e-9)), h0_wet + high);
  EXPECT_GT(s.depth(0.5, t_high * (1.0 + 1e-9)), h0_wet + high);
  // Above the critical depth 4 d0/9 the fan never reaches x > 0.
  EXPECT_EQ(s.arrival_time(0.5, s.plateau_depth() - h0_wet + 0.02),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.arrival_time(0.5, d0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.arrival_time(0.0), 0.0);
}

// ------------------------------------------------------------ Stoker profile

TEST(Analytic, StokerConservesMass)
{
  for (const double d0 : {0.4, 0.63, 0.82})
    for (const double h0 : {0.01, 0.05, 0.1, 0.3})
      for (const double t : {1.0, 7.0})
        {
          const Stoker s(d0, h0, g);
          const double c0 = s.c0(), U = s.bore_celerity(), margin = 1.5;
          const double a = -c0 * t - margin, b = U * t + margin;
          const double mass = integrate([&](double x) { return s.depth(x, t); },
                                        {a, -c0 * t, s.fan_tail_position(t), U * t, b});
          const double expected = d0 * (c0 * t + margin) + h0 * (U * t + margin);
          EXPECT_NEAR(mass, expected, 1e-12 * expected)
            << "d0 = " << d0 << ", h0 = " << h0 << ", t = " << t;
        }
}

TEST(Analytic, StokerIsContinuousAtTheFanEdges)
{
  for (const double h0 : {0.05, 0.2})
    {
      const Stoker s(0.63, h0, g);
      const double t = 3.0, eps = 1e-9;
      const double head = s.negative_wave_position(t), tail = s.fan_tail_position(t);
      EXPECT_NEAR(s.depth(head + eps, t), 0.63, 1e-8);
      EXPECT_NEAR(s.velocity(head + eps, t), 0.0, 1e-8);
      EXPECT_NEAR(s.depth(tail - eps, t), s.plateau_depth(), 1e-8);
      EXPECT_NEAR(s.depth(tail + eps, t), s.plateau_depth(), 1e-8);
      EXPECT_NEAR(s.velocity(tail - eps, t), s.plateau_velocity(), 1e-8);
      EXPECT_NEAR(s.velocity(tail + eps, t), s.plateau_velocity(), 1e-8);
      // The bore is a jump from h2 down to the still water.
      EXPECT_EQ(s.depth(s.bore_position(t) - eps, t), s.plateau_depth());
      EXPECT_EQ(s.depth(s.bore_position(t) + eps, t), h0);
      EXPECT_EQ(s.velocity(s.bore_position(t) + eps, t), 0.0);
      // Subcritical at the dam for h0/d0 > 0.1383: the plateau covers x = 0.
      if (h0 / 0.63 > 0.1383)
        {
          EXPECT_FALSE(s.critical_at_dam());
          EXPECT_EQ(s.depth(0.0, t), s.plateau_depth());
        }
    }
}

TEST(Analytic, StokerTendsToRitterAsStillWaterVanishes)
{
  const double d0 = 0.4, t = 3.0;
  const Ritter r(d0, g);
  const Stoker dry(d0, 0.0, g);
  EXPECT_EQ(dry.bore_celerity(), 2.0 * r.c0());
  EXPECT_EQ(dry.plateau_depth(), 0.0);
  for (double x = -8.0; x <= 14.0; x += 0.25)
    {
      EXPECT_DOUBLE_EQ(dry.depth(x, t), r.depth(x, t)) << "x = " << x;
      EXPECT_DOUBLE_EQ(dry.velocity(x, t), r.velocity(x, t)) << "x = " << x;
    }

  double previous_U = 0.0, previous_error = std::numeric_limits<double>::infinity();
  for (const double h0 : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12})
    {
      const Stoker s(d0, h0, g);
      EXPECT_GT(s.bore_celerity(), previous_U);
      EXPECT_LT(s.bore_celerity(), 2.0 * r.c0());
      previous_U = s.bore_celerity();
      // L1 distance between the profiles decreases towards 0.
      const double front = 2.0 * r.c0() * t;
      const double error =
        integrate([&](double x) { return std::abs(s.depth(x, t) - r.depth(x, t)); },
                  {-r.c0() * t, s.fan_tail_position(t), s.bore_position(t), front});
      EXPECT_LT(error, previous_error) << "h0 = " << h0;
      previous_error = error;
    }
  EXPECT_NEAR(previous_U, 2.0 * r.c0(), 0.02 * r.c0());
  EXPECT_LT(previous_error, 1e-3 * d0 * r.c0() * t);
}

TEST(Analytic, InvalidInputsThrow)
{
  EXPECT_THROW(Stoker(0.4, 0.4, g), std::invalid_argument);
  EXPECT_THROW(Stoker(0.4, 0.5, g), std::invalid_argument);
  EXPECT_THROW(Stoker(0.4, -0.01, g), std::invalid_argument);
  EXPECT_THROW(Stoker(0.0, 0.0, g), std::invalid_argument);
  EXPECT_THROW(Stoker(0.4, 0.05, 0.0), std::invalid_argument);
  EXPECT_THROW(Ritter(-1.0, g), std::invalid_argument);
  EXPECT_THROW(montes_bore_celerity(0.4, 0.0, g), std::invalid_argument);
  EXPECT_THROW(montes_bore_celerity(0.4, 0.4, g), std::invalid_argument);
  EXPECT_THROW(bore_celerity_from_plateau(0.01, 0.05, g), std::invalid_argument);
  EXPECT_THROW(bore_celerity_from_plateau(0.1, 0.0, g), std::invalid_argument);
  EXPECT_THROW(ChansonFrictionFront(0.4, -0.01, g), std::invalid_argument);
  EXPECT_THROW(arrival_time(1.0, 0.4, 0.4), std::invalid_argument);
}

TEST(Analytic, MontesDepartsFromStokerNearTheDryBed)
{
  // The fit is bounded by U/sqrt(g h0) -> 0.63545/0.00251 while Stoker's
  // ratio grows without bound: for the dry-bed limit it is unusable.
  const double d0 = 0.4, h0 = 1e-7;
  EXPECT_LT(montes_bore_celerity(d0, h0, g), 0.5 * Stoker(d0, h0, g).bore_celerity());
}

// ------------------------------------------------------------ friction front

TEST(Analytic, FrictionFrontWithoutFrictionIsRitter)
{
  const double d0 = 0.63;
  const ChansonFrictionFront c(d0, 0.0, g);
  const Ritter r(d0, g);
  for (const double t : {0.0, 0.1, 1.0, 10.0, 100.0})
    {
      EXPECT_DOUBLE_EQ(c.celerity(t), 2.0 * r.c0());
      EXPECT_DOUBLE_EQ(c.front_position(t), r.front_position(t));
      EXPECT_DOUBLE_EQ(c.front_speed(t), 2.0 * r.c0());
      for (const double x : {-5.0, 0.0, 3.0, 12.0})
        EXPECT_DOUBLE_EQ(c.depth(x, t), r.depth(x, t));
    }
  EXPECT_DOUBLE_EQ(c.arrival_time(14.0), r.arrival_time(14.0));
}

TEST(Analytic, FrictionFrontIsSlowerAndSlowsDown)
{
  for (const double d0 : {0.4, 0.82})
    for (const double f : {0.005, 0.02, 0.05})
      {
        const ChansonFrictionFront c(d0, f, g);
        const double c0 = c.c0();
        EXPECT_DOUBLE_EQ(c.celerity(0.0), 2.0 * c0);
        double previous_U = 2.0 * c0, previous_speed = 2.0 * c0, previous_x = 0.0;
        for (const double t : {0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 40.0})
          {
            const double U = c.celerity(t), xs = c.front_position(t), speed = c.front_speed(t);
            EXPECT_LT(U, previous_U) << "t = " << t;
            EXPECT_LT(speed, previous_speed) << "t = " << t;
            EXPECT_GT(xs, previous_x) << "t = " << t;
            EXPECT_LT(xs, 2.0 * c0 * t);
            // Chanson's cubic.
            const double u = U / c0, T = t * std::sqrt(g / d0);
            EXPECT_NEAR(u * u * u - 8.0 * (0.75 - 3.0 * f * T / 8.0) * u * u + 12.0 * u - 8.0,
                        0.0, 1e-12);
            // Front position from the tip length (Chanson's form) agrees with
            // the simplified x_s = (1/2 + 3u/4) c0 t.
            const double x1 = (1.5 * u - 1.0) * c0 * t;
            const double L  = 4.0 * d0 * std::pow(1.0 - 0.5 * u, 4) / (f * u * u);
            EXPECT_NEAR(xs, x1 + L, 1e-10 * xs);
            EXPECT_NEAR(c.tip_start_position(t), x1, 1e-12 * c0 * t);
            // Inverse.
            EXPECT_NEAR(c.arrival_time(xs), t, 1e-10 * t);
            // Gauge definition: first time the depth exceeds 1 cm.
            const double t_gauge = c.arrival_time(xs, 0.01);
            EXPECT_GT(t_gauge, t);
            EXPECT_LE(c.depth(xs, t_gauge * (1.0 - 1e-9)), 0.01);
            EXPECT_GT(c.depth(xs, t_gauge * (1.0 + 1e-9)), 0.01);
            // Front speed is the derivative of the front position.
            const double dt = 1e-6 * t;
            EXPECT_NEAR(speed, (c.front_position(t + dt) - c.front_position(t - dt)) / (2.0 * dt),
                        1e-6 * c0);
            previous_U = U, previous_speed = speed, previous_x = xs;
          }
        // More friction, slower front.
        EXPECT_GT(c.arrival_time(14.0), Ritter(d0, g).arrival_time(14.0));
        EXPECT_LT(ChansonFrictionFront(d0, 2.0 * f, g).front_position(3.0), c.front_position(3.0));
      }
  // Early times: (2 - u)^3 ~ 12 f T (relative correction O(2 - u)).
  const double f = 0.02, T = 1e-9;
  EXPECT_NEAR(2.0 - ChansonFrictionFront::dimensionless_celerity(T, f), std::cbrt(12.0 * f * T),
              1e-3 * std::cbrt(12.0 * f * T));
}

TEST(Analytic, FrictionProfileConservesMassAndIsContinuous)
{
  const double d0 = 0.4, f = 0.02;
  const ChansonFrictionFront c(d0, f, g);
  for (const double t : {0.5, 3.5, 10.0, 60.0})
    {
      const double c0 = c.c0(), margin = 1.0, x1 = c.tip_start_position(t), xs = c.front_position(t);
      const double mass = integrate([&](double x) { return c.depth(x, t); },
                                    {-c0 * t - margin, -c0 * t, x1, xs}, 512);
      EXPECT_NEAR(mass, d0 * (c0 * t + margin), 1e-7 * d0 * (c0 * t + margin)) << "t = " << t;
      const double eps = 1e-9;
      EXPECT_NEAR(c.depth(x1 - eps, t), c.depth(x1 + eps, t), 1e-7);
      EXPECT_NEAR(c.state(x1 - eps, t).u, c.state(x1 + eps, t).u, 1e-7);
      EXPECT_NEAR(c.depth(x1, t), d0 * std::pow(1.0 - 0.5 * c.celerity(t) / c0, 2), 1e-12);
      EXPECT_EQ(c.depth(xs + eps, t), 0.0);
      EXPECT_GT(c.depth(xs - 1e-3, t), 0.0);
    }
}
