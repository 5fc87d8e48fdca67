// SWE solver: unit, regression and verification tests (issue 3, docs/swe.md §6).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "common/analytic.h"
#include "common/errors.h"
#include "swe/hyperbolic_system.h"
#include "swe/solver_impl.h"

using namespace tsunamix;

namespace
{
  RunParameters swe_parameters(int dim, double L, double Lc, double d0, double h0, double dx)
  {
    RunParameters p;
    p.mode                          = "swe";
    p.dimension                     = dim;
    p.dam_break.reservoir_length    = L;
    p.dam_break.channel_length      = Lc;
    p.dam_break.impoundment_depth   = d0;
    p.dam_break.still_water_depth   = h0;
    p.dam_break.open_end            = false;
    p.dam_break.channel_width       = 0.2;
    p.swe.cell_size                 = dx;
    p.swe.cfl_number                = 0.9;
    p.swe.right_boundary            = "wall";
    p.gauges.arrival_threshold      = 0.01;
    return p;
  }

  template <int dim>
  void run_to(swe::SweSolver<dim> &s, double T)
  {
    while (s.time() < T - 1e-14)
      {
        const double dt = std::min(s.stable_time_step(), T - s.time());
        s.advance(dt);
      }
  }
} // namespace

TEST(SweHyperbolicSystem, WaveSpeedBoundIsAnUpperBound)
{
  std::mt19937                           gen(42);
  std::uniform_real_distribution<double> logh(-6, 0), uu(-3, 3);
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n)
    {
      const double hL = std::pow(10.0, logh(gen)), hR = std::pow(10.0, logh(gen));
      const double uL = uu(gen), uR = uu(gen);
      const double hs = swe::exact_star_depth(hL, uL, hR, uR);
      // exact extreme speeds
      const double cL = std::sqrt(swe::gravity * hL), cR = std::sqrt(swe::gravity * hR);
      double l1, l2;
      if (hs == 0.0)
        {
          l1 = uL - cL;
          l2 = uR + cR;
        }
      else
        {
          l1 = hs > hL ? uL - cL * std::sqrt(hs * (hs + hL) / (2 * hL * hL)) : uL - cL;
          l2 = hs > hR ? uR + cR * std::sqrt(hs * (hs + hR) / (2 * hR * hR)) : uR + cR;
        }
      const double exact = std::max(std::max(-l1, 0.0), std::max(l2, 0.0));
      const double bound = swe::max_wave_speed(hL, uL, hR, uR, 1e-12);
      ASSERT_GE(bound, exact * (1 - 1e-10)) << hL << " " << uL << " " << hR << " " << uR;
      // measured against the naive speed max(|u| + c), which is not a bound but sets the scale
      const double naive = std::max(std::abs(uL) + cL, std::abs(uR) + cR);
      worst = std::max(worst, (bound - exact) / naive);
    }
  // not uselessly loose either (the worst case is two colliding thin streams,
  // where the two-rarefaction depth overestimates h*)
  std::printf("worst (bound - exact) / max(|u| + c): %.3f\n", worst);
  EXPECT_LT(worst, 1.0);
}

TEST(SweRitter, Smoke)
{
  const char *env = std::getenv("SWE_N");
  const int   n   = env ? std::atoi(env) : 400;
  auto p = swe_parameters(1, 5, 5, 0.005, 0.0, 10.0 / n);
  p.swe.dry_depth = 1e-9;
  swe::SweSolver<1> s(p, MPI_COMM_WORLD);
  s.prepare();
  run_to(s, 6.0);
  analytic::Ritter ritter(0.005);
  const auto e = s.l1_error([&](double x) { return ritter.depth(x, 6.0); });
  std::printf("n %d L1 %g L1/|Omega| %g rel %g steps %llu min h %g\n", n, e.first, e.first / 10,
              e.first / e.second, s.work().steps, s.min_depth());
}
