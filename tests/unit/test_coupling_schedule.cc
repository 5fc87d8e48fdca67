// The coupling schedule (coupling/coupled_solver.cc, docs/coupling.md §3) with
// fake solvers: SPH sub-steps to the SWE step, the inlet state interpolated
// in time between the SWE's two levels, the exchange filter of the SWE's
// exterior state, the counted-once mass ledger, checkpoint + reconnect. The
// fakes hold a few numbers each; what the coupler does with them is checked.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "common/binary_io.h"
#include "common/errors.h"
#include "common/run_parameters.h"
#include "coupling/coupled_solver.h"
#include "coupling/overlap.h"

using namespace tsunamix;

namespace
{
  using binary::get;
  using binary::get_vector;
  using binary::put;
  using binary::put_vector;

  /// The interface between the fakes: volume (m^2, 2D) the SWE let out at
  /// x_R that the SPH has not taken in yet.
  struct Pipe
  {
    double pending = 0;
  };

  /// A fake SWE on [-L, x_R]: nodes on the generated uniform mesh with a volume
  /// each, a linear-in-time state (h, q) at every gauge, and each step a
  /// volume let in upstream and one let out at x_R into the pipe.
  class FakeSwe final : public swe::CouplableSolver
  {
  public:
    FakeSwe(const double L, const double dx, std::shared_ptr<Pipe> p)
      : pipe(std::move(p))
    {
      for (double x = -L; x < -0.5 + 1e-12; x += dx)
        nodes.push_back({x, 0.0});
      nodes[0][1]              = 2.0;   // upstream: counted whole
      node_at(-1.0)[1]         = 0.5;   // on x_i: counted half
      node_at(-0.75)[1]        = 0.25;  // in the overlap: the SPH's
    }

    std::array<double, 2> &node_at(const double x)
    {
      for (auto &n : nodes)
        if (std::abs(n[0] - x) < 1e-9)
          return n;
      throw std::logic_error("no node there");
    }

    // Solver
    void   prepare() override { ++prepared; }
    double time() const override { return t; }
    double stable_time_step() override { return 0.25; }
    void   advance(const double dt) override
    {
      // the exterior state this step sees (evaluated at its start)
      seen.push_back(exterior(t, -0.5, 0.0));
      nodes[0][1] += in_per_step;
      boundary[0] -= in_per_step;
      nodes[0][1] -= out_per_step;
      boundary[1] += out_per_step;
      pipe->pending += out_per_step;
      t += dt;
    }
    std::vector<double> depths(const std::vector<double> &x) const override
    {
      return std::vector<double>(x.size(), 0.5 + 0.25 * t);
    }
    std::vector<double> discharges(const std::vector<double> &x) const override
    {
      return std::vector<double>(x.size(), 0.1 + 0.5 * t);
    }
    double      front_position() const override { return 0; }
    MassBalance mass_balance() const override
    {
      MassBalance b;
      for (const auto &n : nodes)
        b.current += n[1];
      return b;
    }
    void                write_fields(const std::string &) override {}
    nlohmann::json      sizes() const override { return {{"cells", nodes.size()}}; }
    double              probe_spacing() const override { return 0.05; }
    const WorkCounters &work() const override { return counters; }
    void                save_checkpoint(std::ostream &out) const override
    {
      put(out, t);
      put(out, boundary);
      put_vector(out, nodes);
    }
    void load_checkpoint(std::istream &in) override
    {
      get(in, t);
      get(in, boundary);
      get_vector(in, nodes);
    }

    // PrescribedStateBoundary
    void set_exterior_state(const int id, ExteriorFunction f) override
    {
      EXPECT_EQ(id, swe::downstream_boundary_id);
      exterior = std::move(f);
    }
    double boundary_outflow(const int id) const override
    {
      return id == swe::upstream_boundary_id ? boundary[0] : boundary[1];
    }
    double weighted_volume(const std::function<double(double, double)> &w) const override
    {
      double s = 0;
      for (const auto &n : nodes)
        s += w(n[0], 0.0) * n[1];
      return s;
    }

    std::shared_ptr<Pipe>               pipe;
    std::vector<std::array<double, 2>>  nodes; ///< (x, volume m^2)
    std::array<double, 2>               boundary{}; ///< outflow upstream, at x_R
    double                              t            = 0;
    double                              in_per_step  = 1.0 / 32;
    double                              out_per_step = 1.0 / 64;
    int                                 prepared     = 0;
    ExteriorFunction                    exterior;
    std::vector<std::array<double, 3>>  seen;
    WorkCounters                        counters;
  };


  /// A fake SPH on [x_i, Lc]: a fixed stable step, the pipe's volume taken in
  /// at its inlet in its next sub-step (unless it drops every drop_every-th
  /// one), a steady outflow, station means from a schedule.
  class FakeSph final : public sph::CouplableSolver
  {
  public:
    FakeSph(const double h, std::shared_ptr<Pipe> p, const double rho0)
      : pipe(std::move(p))
      , rho0(rho0)
      , h_s(h)
    {}

    // Solver
    void   prepare() override {}
    double time() const override { return t; }
    double stable_time_step() override { return h_s; }
    void   advance(const double h) override
    {
      substeps.push_back(h);
      inlet.push_back({t, source(t)[0], source(t)[1]});
      if (pipe->pending != 0 && (drop_every == 0 || ++received % drop_every != 0))
        {
          balance.inflow += rho0 * pipe->pending;
          balance.current += rho0 * pipe->pending;
        }
      pipe->pending = 0;
      balance.outflow += outflow_rate * h;
      balance.current -= outflow_rate * h;
      t += h;
    }
    std::vector<double> depths(const std::vector<double> &x) const override
    {
      return std::vector<double>(x.size(), 0.0);
    }
    std::vector<double> discharges(const std::vector<double> &x) const override
    {
      return std::vector<double>(x.size(), 0.0);
    }
    double              front_position() const override { return 0; }
    MassBalance         mass_balance() const override { return balance; }
    void                write_fields(const std::string &) override {}
    nlohmann::json      sizes() const override { return {{"particles", 1}}; }
    double              probe_spacing() const override { return 0.02; }
    const WorkCounters &work() const override { return counters; }
    std::vector<std::array<double, 6>> structure_boxes() const override { return boxes; }
    void save_checkpoint(std::ostream &out) const override
    {
      put(out, t);
      put(out, balance);
      put(out, means_taken);
    }
    void load_checkpoint(std::istream &in) override
    {
      get(in, t);
      get(in, balance);
      get(in, means_taken);
    }

    // CouplingFace
    void set_inflow_source(Source s, const InletImposes i) override
    {
      source  = std::move(s);
      imposes = i;
    }
    void set_coupling_stations(const std::vector<double> &x) override { stations = x; }
    std::vector<std::array<double, 2>> take_station_means() override
    {
      // (h, q) at x_R: one value at the start, a step change after it
      return {means_taken++ == 0 ? std::array<double, 2>{0.2, 0.05} :
                                   std::array<double, 2>{0.3, 0.12}};
    }

    std::shared_ptr<Pipe>              pipe;
    double                             rho0, h_s;
    double                             t            = 0;
    double                             outflow_rate = 1.0 / 16; ///< kg/s
    int                                drop_every   = 0;
    int                                received     = 0;
    int                                means_taken  = 0;
    MassBalance                        balance;
    Source                             source;
    InletImposes                       imposes = InletImposes::discharge;
    std::vector<double>                stations;
    std::vector<double>                substeps;
    std::vector<std::array<double, 3>> inlet; ///< (t, h, U) the source gave at each sub-step
    std::vector<std::array<double, 6>> boxes;
    WorkCounters                       counters;
  };


  /// The run both fakes stand for: SWE [-4, -0.5] at cell size 0.25, overlap [-1, -0.5].
  struct Rig
  {
    RunParameters            prm;
    coupling::Overlap        overlap;
    std::shared_ptr<Pipe>    pipe = std::make_shared<Pipe>();
    FakeSwe                 *swe  = nullptr;
    FakeSph                 *sph  = nullptr;
    std::unique_ptr<Solver>  solver;

    explicit Rig(const double h_s, const double filter_time = 0.0, const int drop_every = 0)
    {
      prm.mode                           = Mode::coupled;
      prm.dam_break.reservoir_length     = 4.0;
      prm.swe.cell_size                  = 0.25;
      prm.sph.particle_spacing           = 0.01;
      prm.sph.reference_density          = 1000.0;
      prm.coupling.exchange_filter_time  = filter_time;
      overlap.x_inlet                    = -1.0;
      overlap.x_swe                      = -0.5;
      overlap.polygon                    = {{-1.0, 0.0}, {-0.5, 0.0}, {-0.5, 1.0}, {-1.0, 1.0}};
      auto w = std::make_unique<FakeSwe>(4.0, 0.25, pipe);
      auto s = std::make_unique<FakeSph>(h_s, pipe, prm.sph.reference_density);
      s->drop_every = drop_every;
      swe           = w.get();
      sph           = s.get();
      solver        = coupling::couple(prm, overlap, std::move(w), std::move(s));
    }

    nlohmann::json ledger() const { return solver->statistics()["coupling"]; }
  };
} // namespace


// The SPH steps to the end of the SWE step exactly: its stable step while two
// or more fit, then the rest whole or in two even halves (no sliver).
TEST(CouplingSchedule, SubStepsEndOnTheSweStep)
{
  Rig a(0.3125);
  a.solver->prepare();
  a.solver->advance(1.0);
  EXPECT_EQ(a.sph->substeps, (std::vector<double>{0.3125, 0.3125, 0.1875, 0.1875}));
  EXPECT_EQ(a.sph->time(), 1.0);
  EXPECT_EQ(a.ledger()["time"]["sph_substeps"], 4);

  Rig b(0.375);
  b.solver->prepare();
  b.solver->advance(1.0);
  EXPECT_EQ(b.sph->substeps, (std::vector<double>{0.375, 0.3125, 0.3125}));

  Rig c(2.0); // the SPH's step longer than the SWE's: one sub-step of the SWE's length
  c.solver->prepare();
  c.solver->advance(0.5);
  c.solver->advance(0.5);
  EXPECT_EQ(c.sph->substeps, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(c.solver->time(), 1.0);
}


// The SPH inlet gets the SWE's (h, U) at x_i interpolated linearly in time
// between the SWE's levels at the start and the end of the step.
TEST(CouplingSchedule, InletStateInterpolatedInTime)
{
  Rig r(0.125);
  r.solver->prepare();
  EXPECT_EQ(r.sph->imposes, sph::CouplingFace::InletImposes::state); // Inlet condition = state
  EXPECT_EQ(r.sph->stations, (std::vector<double>{-0.5}));           // sampled at x_R
  r.solver->advance(0.5);
  r.solver->advance(0.5);
  ASSERT_EQ(r.sph->inlet.size(), 8u);
  const auto h = [](const double t) { return 0.5 + 0.25 * t; };
  const auto U = [&](const double t) { return (0.1 + 0.5 * t) / h(t); };
  for (const auto &s : r.sph->inlet)
    {
      const double t0 = s[0] < 0.5 ? 0.0 : 0.5, w = (s[0] - t0) / 0.5;
      EXPECT_NEAR(s[1], h(s[0]), 1e-14) << "t = " << s[0]; // h linear in t: exact
      EXPECT_NEAR(s[2], U(t0) + w * (U(t0 + 0.5) - U(t0)), 1e-14) << "t = " << s[0];
    }
  // beyond the level at the end of the step: held there
  EXPECT_NEAR(r.sph->source(7.0)[0], h(1.0), 1e-14);
}


// The SWE's exterior state at x_R: the SPH's step-mean section state,
// low-passed with Exchange filter time T_f: e += (1 - exp(-dt / T_f)) (m - e).
TEST(CouplingSchedule, ExchangeFilter)
{
  for (const double T_f : {0.0, 0.5})
    {
      Rig r(0.125, T_f);
      r.solver->prepare();
      for (int n = 0; n < 6; ++n)
        r.solver->advance(0.25);
      ASSERT_EQ(r.swe->seen.size(), 6u);
      // the first step sees the SPH's state at the start, (h, q) = (0.2, 0.05)
      EXPECT_DOUBLE_EQ(r.swe->seen[0][0], 0.2);
      EXPECT_DOUBLE_EQ(r.swe->seen[0][1], 0.05 / 0.2);
      for (int n = 1; n < 6; ++n)
        {
          // the means are 0.3, 0.12 from the first step on
          const double decay = T_f > 0 ? std::exp(-n * 0.25 / T_f) : 0.0;
          const double eh = 0.3 + (0.2 - 0.3) * decay, eq = 0.12 + (0.05 - 0.12) * decay;
          EXPECT_NEAR(r.swe->seen[n][0], eh, 1e-14) << "T_f " << T_f << " step " << n;
          EXPECT_NEAR(r.swe->seen[n][1], eq / eh, 1e-13) << "T_f " << T_f << " step " << n;
          EXPECT_EQ(r.swe->seen[n][2], 0.0);
        }
    }
}


// Counted once: the SPH's fluid plus the SWE's water upstream of x_i (the
// lumped volume on x_i half, the overlap's none). With every transfer taken
// in, the ledger closes to round-off; a dropped transfer shows in both the
// exchange difference and the imbalance.
TEST(CouplingSchedule, LedgerCountsOnceAndCloses)
{
  Rig r(0.125);
  r.sph->balance.current = r.sph->balance.initial = 50.0;
  r.solver->prepare();
  auto l = r.ledger();
  EXPECT_DOUBLE_EQ(l["counted_once"]["initial"].get<double>(), 1000.0 * (2.0 + 0.5 * 0.5) + 50.0);
  for (int n = 0; n < 8; ++n)
    r.solver->advance(0.25);
  l = r.ledger();
  EXPECT_DOUBLE_EQ(l["exchange"]["swe_to_sph"].get<double>(), 1000.0 * 8 / 64);
  EXPECT_EQ(l["exchange"]["difference"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(l["counted_once"]["inflow"].get<double>(), 1000.0 * 8 / 32);
  EXPECT_DOUBLE_EQ(l["counted_once"]["outflow"].get<double>(), 2.0 / 16);
  EXPECT_NEAR(l["counted_once"]["imbalance"].get<double>(), 0.0, 1e-12);
  const auto b = r.solver->mass_balance();
  EXPECT_NEAR(b.current + b.outflow - b.inflow - b.initial, 0.0, 1e-12);

  Rig d(0.125, 0.0, 3); // the SPH drops every third transfer
  d.solver->prepare();
  for (int n = 0; n < 8; ++n)
    d.solver->advance(0.25);
  const auto ld = d.ledger();
  EXPECT_DOUBLE_EQ(ld["exchange"]["difference"].get<double>(), 1000.0 * 2 / 64);
  EXPECT_NEAR(ld["counted_once"]["imbalance"].get<double>(), -1000.0 * 2 / 64, 1e-9);
}


// A checkpoint taken after three steps and loaded into fresh solvers
// reconnects them (the SWE's exterior state and the SPH's inlet source are set
// again) and continues bitwise as the run that never stopped.
TEST(CouplingSchedule, CheckpointAndReconnect)
{
  Rig a(0.125, 0.5);
  a.solver->prepare();
  for (int n = 0; n < 3; ++n)
    a.solver->advance(0.25);
  std::stringstream file;
  a.solver->save_checkpoint(file);

  Rig b(0.125, 0.5);
  b.pipe->pending = a.pipe->pending;
  b.solver->load_checkpoint(file);
  ASSERT_TRUE(b.swe->exterior) << "the SWE's exterior state is not reconnected";
  ASSERT_TRUE(b.sph->source) << "the SPH's inlet is not reconnected";
  EXPECT_EQ(b.swe->prepared, 0);
  EXPECT_EQ(b.solver->time(), a.solver->time());
  const auto seen_a = a.swe->seen.size(), inlet_a = a.sph->inlet.size();
  for (int n = 0; n < 3; ++n)
    {
      a.solver->advance(0.25);
      b.solver->advance(0.25);
    }
  ASSERT_EQ(b.swe->seen.size(), 3u);
  for (std::size_t n = 0; n < 3; ++n)
    EXPECT_EQ(b.swe->seen[n], a.swe->seen[seen_a + n]) << "step " << n;
  ASSERT_EQ(b.sph->inlet.size(), a.sph->inlet.size() - inlet_a);
  for (std::size_t n = 0; n < b.sph->inlet.size(); ++n)
    EXPECT_EQ(b.sph->inlet[n], a.sph->inlet[inlet_a + n]) << "sub-step " << n;
  EXPECT_EQ(b.ledger().dump(), a.ledger().dump());

  std::stringstream other;
  put(other, std::uint32_t{0x12345678});
  Rig c(0.125);
  EXPECT_THROW(c.solver->load_checkpoint(other), InputError);
}


// A structure must stand downstream of the overlap and the kernel support.
TEST(CouplingSchedule, StructureInTheOverlapRefused)
{
  RunParameters     prm;
  coupling::Overlap o;
  o.x_inlet = -1.0;
  o.x_swe   = -0.5;
  auto pipe = std::make_shared<Pipe>();
  auto sph  = std::make_unique<FakeSph>(0.1, pipe, 1000.0);
  sph->boxes = {{-0.6, 0.0, 0.0, -0.4, 0.0, 0.1}};
  EXPECT_THROW(coupling::couple(prm, o, std::make_unique<FakeSwe>(4.0, 0.25, pipe), std::move(sph)),
               InputError);
}


// A Gmsh SWE mesh is refused in coupled mode (the interface boundary and the
// ledger weights assume the generated mesh), before any solver is built.
TEST(CouplingSchedule, MeshFileRefused)
{
  RunParameters prm;
  prm.mode          = Mode::coupled;
  prm.swe.mesh_file = "channel.msh";
  coupling::Overlap o;
  try
    {
      coupling::make_solver(prm, MPI_COMM_WORLD, o);
      FAIL() << "no InputError";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("SWE/Mesh file"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("Mode = coupled"), std::string::npos) << e.what();
    }
}
