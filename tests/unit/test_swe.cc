// SWE solver: unit, regression and verification tests (docs/swe.md §6).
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
    p.mode                          = Mode::swe;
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
      const double hs = swe::exact_star_depth(hL, uL, hR, uR, analytic::default_gravity);
      // exact extreme speeds
      const double cL = std::sqrt(analytic::default_gravity * hL),
                   cR = std::sqrt(analytic::default_gravity * hR);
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
      const double bound = swe::max_wave_speed(hL, uL, hR, uR, 1e-12, analytic::default_gravity);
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

namespace
{
  /// One row of a ryujin-style convergence table: resolution, L1 error, rate.
  struct ConvergenceRow
  {
    int    n;
    double error;
    double rate;
  };

  /// Read "n error rate" rows ('#' comments) stored next to the test.
  std::vector<ConvergenceRow> read_baseline(const std::string &name)
  {
    std::ifstream               in(std::string(TSUNAMIX_SOURCE_DIR) + "/tests/unit/" + name);
    std::vector<ConvergenceRow> rows;
    std::string                 line;
    while (std::getline(in, line))
      {
        if (line.empty() || line[0] == '#')
          continue;
        std::istringstream l(line);
        ConvergenceRow     r{};
        l >> r.n >> r.error >> r.rate;
        rows.push_back(r);
      }
    return rows;
  }

  /// Compare a measured table with the stored one: errors may not grow by
  /// more than 2 %, rates may not drop by more than 0.05.
  void check_against_baseline(const std::vector<ConvergenceRow> &measured,
                              const std::string                 &name)
  {
    std::printf("# %s (measured)\n#    n   L1 error (normalised)   rate\n", name.c_str());
    for (const auto &r : measured)
      std::printf("%6d   %.6e   %.3f\n", r.n, r.error, r.rate);
    const auto stored = read_baseline(name);
    ASSERT_EQ(stored.size(), measured.size()) << "baseline tests/unit/" << name << " missing";
    for (std::size_t k = 0; k < stored.size(); ++k)
      {
        EXPECT_EQ(stored[k].n, measured[k].n);
        EXPECT_LE(measured[k].error, 1.02 * stored[k].error) << "n = " << measured[k].n;
        if (k > 0)
          EXPECT_GE(measured[k].rate, stored[k].rate - 0.05) << "n = " << measured[k].n;
      }
  }

  template <int dim>
  double mass_error(const swe::SweSolver<dim> &s)
  {
    const auto m = s.mass_balance();
    return std::abs(m.current - (m.initial + m.inflow - m.outflow)) / m.initial;
  }
} // namespace


// ---- well-balancing: lake at rest over a bump that emerges (wet and dry) --
template <int dim>
void lake_at_rest(const int n_steps)
{
  auto p                    = swe_parameters(dim, 2.0, 2.0, 0.3, 0.3, 0.05);
  p.swe.bathymetry          = "bump";
  p.swe.bump_height         = 0.5; // crest 0.2 m above the lake: a dry island
  p.swe.bump_center         = 0.3;
  p.swe.bump_half_width     = 0.8;
  p.swe.initial_state       = "lake at rest";
  swe::SweSolver<dim> s(p, MPI_COMM_WORLD);
  s.prepare();
  int n_dry = 0;
  for (unsigned i = 0; i < s.graph().n_owned; ++i)
    n_dry += s.state().h[i] == 0.0;
  ASSERT_GT(n_dry, 0) << "the island must be dry";
  const double m0 = s.mass_balance().current;
  for (int k = 0; k < n_steps; ++k)
    {
      s.advance(s.stable_time_step());
      ASSERT_LT(s.max_velocity(), 1e-12) << "step " << k;
    }
  std::printf("lake at rest %dD: %d steps to t = %.3f s, max |v| = %.2e m/s\n", dim, n_steps,
              s.time(), s.max_velocity());
  EXPECT_LT(std::abs(s.mass_balance().current - m0) / m0, 1e-13);
}

TEST(SweWellBalanced, LakeAtRestWithDryIsland1D) { lake_at_rest<1>(1000); }
TEST(SweWellBalanced, LakeAtRestWithDryIsland2D) { lake_at_rest<2>(1000); }


// ---- Ritter (dry bed): convergence, positivity, mass ----------------------
TEST(SweVerification, RitterConvergence)
{
  // [-5, 5] m, dam at 0, d0 = 0.005 m, dry downstream, t = 6 s (the anchor
  // problem of docs/swe.md §6, shifted so the dam is at x = 0)
  const double             d0 = 0.005, T = 6.0;
  analytic::Ritter         ritter(d0);
  std::vector<ConvergenceRow> rows;
  for (const int n : {200, 400, 800, 1600})
    {
      auto p          = swe_parameters(1, 5, 5, d0, 0.0, 10.0 / n);
      p.swe.dry_depth = 1e-9;
      swe::SweSolver<1> s(p, MPI_COMM_WORLD);
      s.prepare();
      double min_h = 0;
      while (s.time() < T - 1e-14)
        {
          s.advance(std::min(s.stable_time_step(), T - s.time()));
          min_h = std::min(min_h, s.min_depth());
        }
      EXPECT_GE(min_h, 0.0) << "positivity";
      EXPECT_LT(mass_error(s), 1e-12);
      // dry ahead of the exact front stays exactly dry
      EXPECT_EQ(s.depths({ritter.front_position(T) + 0.05})[0], 0.0);
      const auto   e    = s.l1_error([&](double x) { return ritter.depth(x, T); });
      const double err  = e.first / e.second;
      const double rate = rows.empty() ? 0.0 : std::log2(rows.back().error / err);
      rows.push_back({n, err, rate});
    }
  check_against_baseline(rows, "swe_ritter.baseline");
}


// ---- Stoker (wet bed): convergence, plateau, bore celerity ---------------
void stoker_case(const double d0, const double h0, const std::string &baseline)
{
  const double     T = 4.0;
  analytic::Stoker stoker(d0, h0);
  std::vector<ConvergenceRow> rows;
  const std::vector<int> ns = {250, 500, 1000, 2000};
  for (const int n : ns)
    {
      // [-12, 12] m: the negative wave (c0 t <= 11.4 m) and the bore stay inside
      auto p = swe_parameters(1, 12, 12, d0, h0, 24.0 / n);
      swe::SweSolver<1> s(p, MPI_COMM_WORLD);
      s.prepare();
      const double t1 = 0.5 * T;
      run_to(s, t1);
      // bore position: where h crosses the mid height (h0 + h2)/2, scanning from downstream
      auto bore = [&](double t) {
        const double        level = 0.5 * (h0 + stoker.plateau_depth());
        std::vector<double> xs;
        for (double x = stoker.bore_position(t) + 1.0; x > 0; x -= 0.001)
          xs.push_back(x);
        const auto h = s.depths(xs);
        for (std::size_t k = 1; k < xs.size(); ++k)
          if (h[k] >= level)
            return xs[k - 1] + (xs[k] - xs[k - 1]) * (level - h[k - 1]) / (h[k] - h[k - 1]);
        return 0.0;
      };
      const double x1 = bore(t1);
      run_to(s, T);
      const double x2 = bore(T);
      EXPECT_LT(mass_error(s), 1e-12);
      const auto   e    = s.l1_error([&](double x) { return stoker.depth(x, T); });
      const double err  = e.first / e.second;
      const double rate = rows.empty() ? 0.0 : std::log2(rows.back().error / err);
      rows.push_back({n, err, rate});
      if (n == ns.back())
        {
          // plateau: mean depth over the middle half of [fan tail, bore]
          const double a = stoker.fan_tail_position(T), b = stoker.bore_position(T);
          std::vector<double> xs;
          for (int k = 0; k <= 100; ++k)
            xs.push_back(a + (0.25 + 0.5 * k / 100.0) * (b - a));
          const auto h  = s.depths(xs);
          double     h2 = 0;
          for (double v : h)
            h2 += v / h.size();
          const double U = (x2 - x1) / (T - t1);
          std::printf("Stoker d0=%.2f h0=%.2f: h2 = %.5f (exact %.5f, %.3f %%), U = %.4f "
                      "(exact %.4f, %.3f %%)\n",
                      d0, h0, h2, stoker.plateau_depth(),
                      100 * (h2 / stoker.plateau_depth() - 1), U, stoker.bore_celerity(),
                      100 * (U / stoker.bore_celerity() - 1));
          EXPECT_NEAR(h2 / stoker.plateau_depth(), 1.0, 0.01);
          EXPECT_NEAR(U / stoker.bore_celerity(), 1.0, 0.01);
        }
    }
  check_against_baseline(rows, baseline);
}

TEST(SweVerification, StokerConvergence_d040_h005) { stoker_case(0.40, 0.05, "swe_stoker_d040.baseline"); }
TEST(SweVerification, StokerConvergence_d082_h005) { stoker_case(0.82, 0.05, "swe_stoker_d082.baseline"); }
TEST(SweVerification, StokerConvergence_d040_h020) { stoker_case(0.40, 0.20, "swe_stoker_d040_h020.baseline"); }


// ---- mass: walls, outflow, inflow hydrograph ------------------------------
template <int dim>
void mass_balance_case(const std::string &left, const std::string &right, bool expect_out,
                       bool expect_in)
{
  auto p                   = swe_parameters(dim, 2.0, 3.0, 0.4, 0.05, dim == 1 ? 0.01 : 0.05);
  p.swe.left_boundary      = left;
  p.swe.right_boundary     = right;
  p.swe.inflow_hydrograph  = "0:0.05, 1:0.2, 2:0.0";
  p.swe.bathymetry         = "bump";
  p.swe.bump_center        = 1.5;
  p.swe.bump_height        = 0.03;
  p.swe.darcy_friction_factor = 0.02;
  swe::SweSolver<dim> s(p, MPI_COMM_WORLD);
  s.prepare();
  run_to(s, 3.0);
  const auto m = s.mass_balance();
  std::printf("%dD %s/%s: M0 %.6e M %.6e out %.6e in %.6e, relative imbalance %.2e\n", dim,
              left.c_str(), right.c_str(), m.initial, m.current, m.outflow, m.inflow,
              mass_error(s));
  EXPECT_LT(mass_error(s), 1e-12);
  if (expect_out)
    EXPECT_GT(m.outflow, 1e-3 * m.initial);
  else
    EXPECT_LT(std::abs(m.outflow), 1e-14 * m.initial);
  if (expect_in)
    EXPECT_GT(m.inflow, 1e-3 * m.initial);
  EXPECT_GE(s.min_depth(), 0.0);
}

TEST(SweMass, Walls1D) { mass_balance_case<1>("wall", "wall", false, false); }
TEST(SweMass, Outflow1D) { mass_balance_case<1>("wall", "outflow", true, false); }
TEST(SweMass, InflowOutflow1D) { mass_balance_case<1>("inflow", "outflow", true, true); }
TEST(SweMass, Walls2D) { mass_balance_case<2>("wall", "wall", false, false); }
TEST(SweMass, InflowOutflow2D) { mass_balance_case<2>("inflow", "outflow", true, true); }


// ---- 2D channel reproduces the 1D solution along the centre line ----------
TEST(SweVerification, Channel2DMatches1D)
{
  auto p1 = swe_parameters(1, 4, 6, 0.4, 0.05, 0.05);
  auto p2 = p1;
  p2.dimension = 2;
  swe::SweSolver<1> s1(p1, MPI_COMM_WORLD);
  swe::SweSolver<2> s2(p2, MPI_COMM_WORLD);
  s1.prepare();
  s2.prepare();
  run_to(s1, 2.0);
  run_to(s2, 2.0);
  const std::vector<double> xs = {-3, -1, 0, 1, 2, 3, 4, 5};
  const auto h1 = s1.depths(xs), h2 = s2.depths(xs);
  for (std::size_t k = 0; k < xs.size(); ++k)
    EXPECT_NEAR(h1[k], h2[k], 1e-3 * 0.4) << "x = " << xs[k]; // the Q1 stencils differ
  EXPECT_NEAR(s1.front_position(), s2.front_position(), 0.05);
  double qy = 0;
  for (unsigned i = 0; i < s2.graph().n_owned; ++i)
    qy = std::max(qy, std::abs(s2.state().q[1][i]));
  EXPECT_LT(qy, 1e-12) << "a 1D flow in a straight channel has no transverse discharge";
}


// ---- friction: slower front, thin layers stable ---------------------------
TEST(SweFriction, DryBedFrontSlowsAndStaysStable)
{
  auto p                       = swe_parameters(1, 10, 10, 0.4, 0.0, 0.01);
  p.swe.dry_depth              = 1e-6;
  p.swe.darcy_friction_factor  = 0.02;
  swe::SweSolver<1> s(p, MPI_COMM_WORLD);
  s.prepare();
  run_to(s, 2.0);
  analytic::ChansonFrictionFront chanson(0.4, 0.02);
  const double front = s.front_position();
  std::printf("friction f=0.02: front (h > 1 cm) at %.3f m, Chanson %.3f m, Ritter 2c0t %.3f m, "
              "max |v| %.3f m/s\n",
              front, chanson.front_position(2.0), 2 * std::sqrt(9.81 * 0.4) * 2.0,
              s.max_velocity());
  EXPECT_LT(front, 2 * std::sqrt(9.81 * 0.4) * 2.0);
  EXPECT_LT(s.max_velocity(), 2.5 * std::sqrt(9.81 * 0.4)); // no thin-layer blow-up
  EXPECT_NEAR(front / chanson.front_position(2.0), 1.0, 0.15);
}


// ---- bad input -> InputError (exit 2 through the driver) -------------------
TEST(SweInput, RejectsBadParameters)
{
  auto good = swe_parameters(1, 5, 5, 0.4, 0.0, 0.05);
  EXPECT_NO_THROW(swe::make_solver(good, MPI_COMM_WORLD));
  auto expect_input_error = [&](auto change, const char *what) {
    auto p = good;
    change(p);
    try
      {
        swe::make_solver(p, MPI_COMM_WORLD);
        ADD_FAILURE() << what << ": no InputError";
      }
    catch (const InputError &e)
      {
        std::printf("  %s -> %s\n", what, e.what());
      }
  };
  expect_input_error([](RunParameters &p) { p.dam_break.impoundment_depth = -0.1; }, "negative d0");
  expect_input_error([](RunParameters &p) { p.dam_break.still_water_depth = -0.01; }, "negative h0");
  expect_input_error([](RunParameters &p) { p.swe.cell_size = 0; }, "zero cell size");
  expect_input_error([](RunParameters &p) { p.swe.left_boundary = "sponge"; }, "unknown boundary");
  expect_input_error([](RunParameters &p) { p.swe.right_boundary = "Wall"; }, "unknown boundary");
  expect_input_error([](RunParameters &p) { p.swe.left_boundary = "inflow"; }, "inflow without hydrograph");
  expect_input_error([](RunParameters &p) { p.swe.inflow_hydrograph = "0:1, 0:2"; }, "bad hydrograph");
  expect_input_error([](RunParameters &p) { p.swe.polynomial_degree = 2; }, "Q2");
  expect_input_error([](RunParameters &p) { p.swe.bathymetry = "canyon"; }, "bathymetry");
  expect_input_error([](RunParameters &p) { p.swe.cfl_number = 1.5; }, "cfl");
  expect_input_error([](RunParameters &p) { p.dimension = 3; }, "dimension");
  auto p          = good;
  p.dimension     = 2;
  p.swe.mesh_file = "/nonexistent.msh";
  auto s          = swe::make_solver(p, MPI_COMM_WORLD);
  EXPECT_THROW(s->prepare(), InputError) << "missing mesh file";
}


// ---- 2D Gmsh mesh: boundary tags 1 = left, 2 = right, others = wall --------
TEST(SweGeometry, GmshMesh)
{
  // [-1, 1] x [0, 0.5] as two quads, Gmsh 2.2 ASCII
  const std::string file = "swe_test_mesh.msh";
  {
    std::ofstream m(file);
    m << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n6\n"
         "1 -1 0 0\n2 0 0 0\n3 1 0 0\n4 -1 0.5 0\n5 0 0.5 0\n6 1 0.5 0\n$EndNodes\n"
         "$Elements\n8\n"
         "1 1 2 1 1 1 4\n"  // left: physical 1
         "2 1 2 2 2 3 6\n"  // right: physical 2
         "3 1 2 3 3 1 2\n4 1 2 3 3 2 3\n5 1 2 3 3 4 5\n6 1 2 3 3 5 6\n" // walls
         "7 3 2 10 10 1 2 5 4\n8 3 2 10 10 2 3 6 5\n$EndElements\n";
  }
  auto p                  = swe_parameters(2, 1.0, 1.0, 0.2, 0.05, 0.05);
  p.swe.mesh_file         = file;
  p.swe.right_boundary    = "outflow";
  swe::SweSolver<2> s(p, MPI_COMM_WORLD);
  s.prepare();
  int n_out = 0, n_wall = 0;
  for (const auto &b : s.graph().boundary)
    (b.kind == swe::BoundaryKind::outflow ? n_out : n_wall) += 1;
  EXPECT_GT(n_out, 0);
  EXPECT_GT(n_wall, 0);
  EXPECT_LE(std::sqrt(1.0 * 0.5 / s.graph().n_global_cells), 0.0505) << "refined to the cell size";
  run_to(s, 1.0);
  EXPECT_LT(mass_error(s), 1e-12);
  EXPECT_GT(s.mass_balance().outflow, 0.0);
  std::remove(file.c_str());
}
