// The checkpoint file (app/checkpoint_file.h): round trip, and refusal of a
// file that is truncated, corrupted or not a checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "app/checkpoint_file.h"
#include "common/errors.h"
#include "test_driver_fake_solver.h"

using namespace tsunamix;
using namespace tsunamix::app;
namespace fs = std::filesystem;

namespace
{
  std::string read_all(const fs::path &p)
  {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write_all(const fs::path &p, const std::string &s)
  {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << s;
  }
} // namespace

TEST(DriverCheckpoint, Fnv1aKnownValues)
{
  // FNV-1a's 64-bit prime, but an offset basis one digit short of the
  // published 14695981039346656037 (every checkpoint written so far uses
  // it, so it stays); values by hand (Python) from that basis
  EXPECT_EQ(fnv1a(""), 1469598103934665603ull);
  EXPECT_EQ(fnv1a("a"), 0x44bd8ad473cd9906ull);
  EXPECT_EQ(fnv1a("foobar"), 0x88fad7c0a8ff07f2ull);
}

TEST(DriverCheckpoint, PayloadRoundTripAndLayout)
{
  const auto        dir = driver_test::fresh_directory("ckpt_payload");
  const std::string payload("state\0with a zero", 17);
  write_checkpoint_payload(dir, payload);
  EXPECT_FALSE(fs::exists(dir / "state.bin.tmp"));
  EXPECT_EQ(read_checkpoint_payload(dir), payload);
  // magic "TSUNAMIX" (little-endian), size, hash, payload
  const std::string file = read_all(dir / "state.bin");
  ASSERT_EQ(file.size(), 24 + payload.size());
  EXPECT_EQ(file.substr(0, 8), "XIMANUST");
  std::uint64_t size = 0, hash = 0;
  std::memcpy(&size, file.data() + 8, 8);
  std::memcpy(&hash, file.data() + 16, 8);
  EXPECT_EQ(size, payload.size());
  EXPECT_EQ(hash, fnv1a(payload));
  EXPECT_EQ(file.substr(24), payload);
}

TEST(DriverCheckpoint, RefusesCorruptTruncatedForeignOrMissing)
{
  const auto dir = driver_test::fresh_directory("ckpt_corrupt");
  write_checkpoint_payload(dir, std::string(100, 'x'));
  const std::string good = read_all(dir / "state.bin");

  std::string flipped = good;
  flipped[60] ^= 1;
  write_all(dir / "state.bin", flipped);
  EXPECT_THROW(read_checkpoint_payload(dir), InputError);

  write_all(dir / "state.bin", good.substr(0, good.size() - 1));
  EXPECT_THROW(read_checkpoint_payload(dir), InputError);

  write_all(dir / "state.bin", good.substr(0, 12)); // inside the header
  EXPECT_THROW(read_checkpoint_payload(dir), InputError);

  std::string huge = good; // a size beyond the file must not be allocated
  huge[15] = '\x7f';
  write_all(dir / "state.bin", huge);
  EXPECT_THROW(read_checkpoint_payload(dir), InputError);

  std::string foreign = good;
  foreign[0] = 'Y';
  write_all(dir / "state.bin", foreign);
  EXPECT_THROW(read_checkpoint_payload(dir), InputError);

  write_all(dir / "state.bin", good);
  EXPECT_EQ(read_checkpoint_payload(dir), std::string(100, 'x'));

  fs::remove(dir / "state.bin");
  EXPECT_THROW(read_checkpoint_payload(dir), InputError);
}

TEST(DriverCheckpoint, DriverAndSolverStateRoundTrip)
{
  const auto  dir = driver_test::fresh_directory("ckpt_state");
  DriverState s;
  s.steps           = 17;
  s.n_gauge_samples = 5;
  s.gauges.resize(2);
  s.gauges[0].arrived   = true;
  s.gauges[0].arrival   = 0.125;
  s.gauges[0].h_prev    = 0.3;
  s.gauges[0].t_prev    = 0.4;
  s.gauges[0].run_start = 0.125;
  s.gauges[0].n_above   = 3;
  s.gauges[0].sustained = 0.125;
  s.profile_written     = true;
  s.profile_time        = 0.5;
  s.file_sizes          = {{"gauges.csv", 123}};
  s.min_dt              = 1e-4;
  s.max_dt              = 2e-3;
  driver_test::FakeSolver solver;
  solver.t  = 0.75;
  solver.dt = 0.002;
  write_checkpoint(dir, s, solver, true);

  DriverState         r;
  driver_test::FakeSolver back;
  read_checkpoint(dir, r, back);
  EXPECT_EQ(back.t, 0.75);
  EXPECT_EQ(back.dt, 0.002);
  EXPECT_EQ(r.steps, 17u);
  EXPECT_EQ(r.n_gauge_samples, 5u);
  ASSERT_EQ(r.gauges.size(), 2u);
  EXPECT_TRUE(r.gauges[0].arrived);
  EXPECT_EQ(r.gauges[0].arrival, 0.125);
  EXPECT_EQ(r.gauges[0].n_above, 3u);
  EXPECT_EQ(r.gauges[0].sustained, 0.125);
  EXPECT_FALSE(r.gauges[1].arrived);
  EXPECT_TRUE(std::isnan(r.gauges[1].arrival));
  EXPECT_TRUE(std::isnan(r.gauges[1].sustained));
  EXPECT_EQ(r.profile_time, 0.5);
  EXPECT_EQ(r.file_sizes.at("gauges.csv"), 123);
  EXPECT_EQ(r.min_dt, 1e-4);
  EXPECT_EQ(r.max_dt, 2e-3);
}

TEST(DriverCheckpoint, ReadsCheckpointsOfBeforeTheSustainedArrival)
{
  DriverState s;
  s.gauges.resize(1);
  auto j          = s.to_json();
  j["gauges"][0]  = {true, 0.25, 0.1, 0.2}; // 4 entries
  DriverState r;
  r.from_json(j);
  EXPECT_EQ(r.gauges.at(0).arrival, 0.25);
  EXPECT_TRUE(std::isnan(r.gauges[0].sustained));
}
