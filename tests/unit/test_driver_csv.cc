// The run's CSV writer and reader (app/csv.h) and the log's durations
// (app/run_log.h).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/csv.h"
#include "app/run_log.h"
#include "test_driver_fake_solver.h"

using namespace tsunamix;
using namespace tsunamix::app;

TEST(DriverCsv, WrittenRowsReadBackAsColumns)
{
  const auto dir = driver_test::fresh_directory("csv_round_trip");
  {
    CsvFile f;
    f.open((dir / "g.csv").string(), "t,a,b", true, -1);
    write_row(f, 0.0, {1.5, -2.25});
    write_row(f, 0.1, {1.0 / 3.0, 1e-7});
    EXPECT_TRUE(f.is_open());
    EXPECT_GT(f.size(), 0);
  }
  const CsvColumns c = read_columns(dir / "g.csv");
  ASSERT_EQ(c.names, (std::vector<std::string>{"t", "a", "b"}));
  ASSERT_EQ(c.data.size(), 3u);
  EXPECT_EQ(c.data[0], (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(c.data[1][0], 1.5);
  EXPECT_EQ(c.data[1][1], 0.3333333333); // 10 significant digits
  EXPECT_EQ(c.data[2][1], 1e-7);
  ASSERT_NE(c.find("b"), nullptr);
  EXPECT_EQ(c.find("b")->at(0), -2.25);
  EXPECT_EQ(c.find("c"), nullptr);
  EXPECT_TRUE(read_columns(dir / "missing.csv").names.empty());
}

TEST(DriverCsv, ResumeTruncatesToTheCheckpointedSize)
{
  const auto   dir  = driver_test::fresh_directory("csv_resume");
  const auto   path = (dir / "g.csv").string();
  std::int64_t size = 0;
  {
    CsvFile f;
    f.open(path, "t,a", true, -1);
    write_row(f, 0.0, {1.0});
    size = f.size(); // what a checkpoint records
    write_row(f, 0.1, {2.0}); // written after the checkpoint, lost on resume
  }
  {
    CsvFile f;
    f.open(path, "t,a", true, size);
    EXPECT_EQ(f.size(), size);
    write_row(f, 0.1, {3.0});
  }
  std::ifstream     in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "t,a\n0,1\n0.1,3\n");
}

TEST(DriverCsv, OnlyTheRootWrites)
{
  const auto dir = driver_test::fresh_directory("csv_not_root");
  CsvFile    f;
  f.open((dir / "g.csv").string(), "t", false, -1);
  EXPECT_FALSE(f.is_open());
  EXPECT_EQ(f.size(), -1);
  EXPECT_FALSE(std::filesystem::exists(dir / "g.csv"));
}

TEST(DriverLog, FormatSeconds)
{
  EXPECT_EQ(format_seconds(42.4), "42s");
  EXPECT_EQ(format_seconds(187), "3m07s");
  EXPECT_EQ(format_seconds(7500), "2h05m");
  EXPECT_EQ(format_seconds(-1), "?");
  EXPECT_EQ(format_seconds(std::numeric_limits<double>::infinity()), "?");
}
