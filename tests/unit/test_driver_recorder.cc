// The Recorder (app/recorder.h): arrivals and sustained arrivals on
// synthetic depth series, the CSV files and the profile, checkpoint and
// resume, on a fake solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "app/csv.h"
#include "app/recorder.h"
#include "test_driver_fake_solver.h"

using namespace tsunamix;
using namespace tsunamix::app;

namespace
{
  /// Feed the series (t_k, h_k) to one gauge, as the Recorder does.
  GaugeState arrival_of(const std::vector<double> &t, const std::vector<double> &h,
                        const double threshold, const std::uint64_t sustained_samples)
  {
    GaugeState s;
    for (std::size_t k = 0; k < t.size(); ++k)
      update_arrival(s, h[k], t[k], threshold, k == 0, sustained_samples);
    return s;
  }

  /// Two gauges at x = 0.5 and 1 m; a bore h = 10 t - x (m) behind a front at x = 10 t.
  RunParameters bore_case()
  {
    RunParameters p;
    p.gauges.names                 = {"G1", "G2"};
    p.gauges.positions             = {0.5, 1.0};
    p.gauges.output_interval       = 0.01;
    p.gauges.arrival_threshold     = 0.01;
    p.dam_break.still_water_depth  = 0.0;
    p.dam_break.reservoir_length   = 1.0;
    p.dam_break.channel_length     = 2.0;
    p.sph.particle_spacing         = 0.1;
    return p;
  }

  driver_test::FakeSolver bore_solver()
  {
    driver_test::FakeSolver s;
    s.depth     = [](const double x, const double t) { return std::max(0.0, 10 * t - x); };
    s.discharge = [](const double x, const double t) { return 0.5 * std::max(0.0, 10 * t - x); };
    return s;
  }

  /// Sample at t = k / 100 for k = k0 ... k1 - 1, as the time loop does.
  void sample(Recorder &rec, driver_test::FakeSolver &s, const int k0, const int k1)
  {
    for (int k = k0; k < k1; ++k)
      {
        s.t = k * 0.01;
        ASSERT_NEAR(rec.next_gauge_time(), s.t, 1e-12);
        rec.sample_gauges(s.t);
      }
  }
  /// A Recorder on @p s with its files open (resumed: from the checkpoint in @p dir).
  std::unique_ptr<Recorder> start(driver_test::FakeSolver &s, const RunParameters &prm,
                                  const std::filesystem::path &dir, const bool resuming)
  {
    auto rec = std::make_unique<Recorder>(s, prm, dir, resuming, true);
    if (resuming)
      rec->read_checkpoint();
    rec->open_files();
    return rec;
  }
} // namespace

TEST(DriverRecorder, ArrivalIsTheInterpolatedFirstCrossing)
{
  // threshold 1.5: crossed between t = 1 (h 0) and 2 (h 2) at 1.75; the
  // blip falls back, the run from 5.25 (between h 1 and 3) holds 3 samples
  const GaugeState s =
    arrival_of({0, 1, 2, 3, 4, 5, 6, 7, 8}, {0, 0, 2, 0, 0, 1, 3, 3, 3}, 1.5, 3);
  EXPECT_TRUE(s.arrived);
  EXPECT_DOUBLE_EQ(s.arrival, 1.75);
  EXPECT_DOUBLE_EQ(s.sustained, 5.25);
  EXPECT_EQ(s.n_above, 3u);
}

TEST(DriverRecorder, ARunTooShortIsNoSustainedArrival)
{
  const GaugeState s = arrival_of({0, 1, 2, 3, 4}, {0, 2, 2, 0, 0}, 1.0, 3);
  EXPECT_DOUBLE_EQ(s.arrival, 0.5);
  EXPECT_TRUE(std::isnan(s.sustained));
  EXPECT_EQ(s.n_above, 0u);
}

TEST(DriverRecorder, NoArrivalBelowTheThresholdOrAtTheFirstSample)
{
  const GaugeState below = arrival_of({0, 1, 2}, {0, 1.0, 0.5}, 1.0, 1); // not above: equal
  EXPECT_FALSE(below.arrived);
  EXPECT_TRUE(std::isnan(below.arrival));
  GaugeState wet;
  update_arrival(wet, 5.0, 0.0, 1.0, true, 1);
  EXPECT_FALSE(wet.arrived); // wet from the start: arrives at the next sample, at t_prev
  update_arrival(wet, 5.0, 1.0, 1.0, false, 1);
  EXPECT_TRUE(wet.arrived);
  EXPECT_DOUBLE_EQ(wet.arrival, 0.0);
  EXPECT_DOUBLE_EQ(wet.sustained, 0.0);
}

TEST(DriverRecorder, RecordsGaugesArrivalsAndTheProfile)
{
  const RunParameters prm  = bore_case();
  auto                s    = bore_solver();
  const auto          dir  = driver_test::fresh_directory("recorder_bore");
  auto                r    = start(s, prm, dir, false);
  Recorder           &rec  = *r;
  sample(rec, s, 0, 21);
  // G1 (x = 0.5): h = 10 t - 0.5 passes 0.01 m at t = 0.051 s; G2 at 0.101 s
  EXPECT_NEAR(rec.state.gauges[0].arrival, 0.051, 1e-12);
  EXPECT_NEAR(rec.state.gauges[1].arrival, 0.101, 1e-12);
  // 0.1 s at 0.01 s: 10 samples above, G1's by t = 0.15, G2's at the last (0.11 ... 0.2)
  EXPECT_NEAR(rec.state.gauges[0].sustained, 0.051, 1e-12);
  EXPECT_NEAR(rec.state.gauges[1].sustained, 0.101, 1e-12);
  EXPECT_EQ(rec.state.gauges[1].n_above, 10u);
  // the profile when the last gauge registers the front
  ASSERT_TRUE(rec.state.profile_written);
  EXPECT_NEAR(rec.state.profile_time, 0.11, 1e-12);
  const auto profile = read_columns(dir / "profile.csv");
  ASSERT_EQ(profile.names, (std::vector<std::string>{"x", "h"}));
  ASSERT_EQ(profile.data[0].size(), 30u); // -0.95, -0.85, ..., 1.95
  EXPECT_NEAR(profile.data[0][0], -0.95, 1e-9);
  EXPECT_NEAR(profile.data[1][0], 1.1 + 0.95, 1e-9);
  EXPECT_EQ(profile.data[1].back(), 0.0);

  rec.checkpoint(); // flushes the files
  const auto g = read_columns(dir / "gauges.csv");
  ASSERT_EQ(g.names, (std::vector<std::string>{"t", "G1", "G2"}));
  ASSERT_EQ(g.data[0].size(), 21u);
  EXPECT_NEAR(g.data[1].back(), 1.5, 1e-9);
  EXPECT_NEAR(g.data[2].back(), 1.0, 1e-9);
  EXPECT_NEAR(read_columns(dir / "discharge.csv").data[1].back(), 0.75, 1e-9);
  const auto front = read_columns(dir / "front.csv");
  EXPECT_NEAR(front.find("x_front")->back(), 0.4, 1e-9);
  const auto mass = read_columns(dir / "mass.csv");
  EXPECT_NEAR(mass.find("outflow")->back(), 0.2, 1e-9);
  EXPECT_EQ(mass.find("inflow")->back(), 0.0);
}

TEST(DriverRecorder, ResumeContinuesFromTheCheckpoint)
{
  const auto    dir = driver_test::fresh_directory("recorder_resume");
  RunParameters prm = bore_case();
  {
    auto first = bore_solver();
    auto rec   = start(first, prm, dir, false);
    sample(*rec, first, 0, 6); // to t = 0.05: before G1's arrival
    rec->checkpoint();
    sample(*rec, first, 6, 12); // lost: after the checkpoint
  }
  auto      s      = bore_solver();
  auto      resumed = start(s, prm, dir, true);
  Recorder &rec    = *resumed;
  EXPECT_NEAR(s.t, 0.05, 1e-12);
  EXPECT_EQ(rec.state.n_gauge_samples, 6u);
  EXPECT_FALSE(rec.state.gauges[0].arrived);
  sample(rec, s, 6, 21); // the crossing interpolated from the checkpointed last sample
  EXPECT_NEAR(rec.state.gauges[0].arrival, 0.051, 1e-12);
  rec.checkpoint();
  const auto g = read_columns(dir / "gauges.csv");
  ASSERT_EQ(g.data[0].size(), 21u);
  for (std::size_t k = 0; k < 21; ++k)
    EXPECT_NEAR(g.data[0][k], 0.01 * k, 1e-9);
}

TEST(DriverRecorder, StructureFilesOfA2DRun)
{
  const auto    dir = driver_test::fresh_directory("recorder_structure");
  RunParameters prm = bore_case();
  prm.structures.names                   = {"S"};
  prm.structures.design_station_distance = 0.5;
  auto s  = bore_solver();
  s.boxes = {{1.2, 0, 0, 1.4, 0, 0.3}};
  s.loads = {{10, 20, 30, 40, 50, 60}};
  auto     rec = start(s, prm, dir, false);
  sample(*rec, s, 0, 11);
  rec->checkpoint();
  const auto f = read_columns(dir / "forces.csv");
  ASSERT_EQ(f.names, (std::vector<std::string>{"t", "S.Fx", "S.Fz"})); // 2D: Fx, Fz
  EXPECT_EQ(f.data[2].back(), 30.0);
  const auto d = read_columns(dir / "design_stations.csv");
  ASSERT_EQ(d.names, (std::vector<std::string>{"t", "S.h", "S.q"}));
  EXPECT_NEAR(d.data[1].back(), 1.0 - 0.7, 1e-9); // the station at x = 1.2 - 0.5
  EXPECT_NEAR(d.data[2].back(), 0.15, 1e-9);
}
